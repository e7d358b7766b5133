package tiger.ui;

import java.awt.GridLayout;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.JCheckBox;
import javax.swing.JPanel;
import javax.swing.event.ChangeEvent;
import javax.swing.event.ChangeListener;
import tiger.math.Camera;
import tiger.math.Vec3;
import tiger.render.ClipPlane;
import tiger.render.Clipping;

/**
 * The viewer's cuts (docs/rendering.md section 8): six sliders for the crop box in texture coordinates, and a clip
 * plane facing the camera at an adjustable depth from the look-at point. Every edit fires a change event, with
 * {@code getValueIsAdjusting} as the sliders report it. EDT only.
 *
 * @serial exclude
 */
public final class CropClipPanel extends JPanel {
    private static final long serialVersionUID = 1L;
    /** The thinnest crop box the sliders give: a pair that meets or crosses keeps this much. */
    static final double THINNEST = 0.01;

    private final FloatSlider[] crop = new FloatSlider[6]; // X0 X1 Y0 Y1 Z0 Z1
    private final JCheckBox plane = new JCheckBox("Clip plane facing the camera");
    private final FloatSlider depth = new FloatSlider(-0.9, 0.9, 0);

    /** The whole volume, no plane; on the EDT. */
    public CropClipPanel() {
        setLayout(new BoxLayout(this, BoxLayout.Y_AXIS));
        setBorder(BorderFactory.createTitledBorder("Cuts"));
        JPanel box = new JPanel(new GridLayout(3, 2, 6, 2));
        for (int i = 0; i < crop.length; i++) {
            crop[i] = new FloatSlider(0, 1, i % 2);
            crop[i].setName("crop" + "XYZ".charAt(i / 2) + i % 2);
            crop[i].addChangeListener(e -> fire(e));
            box.add(ViewerFrame.row("XYZ".charAt(i / 2) + (i % 2 == 0 ? " from" : " to"), crop[i]));
        }
        add(box);
        plane.setName("clipPlane");
        depth.setName("clipDepth");
        depth.setToolTipText(
                "where the plane crosses the view direction, from the look-at point; what lies nearer is cut");
        add(plane);
        add(ViewerFrame.row("Plane depth", depth));
        plane.addActionListener(e -> fire(new ChangeEvent(this)));
        depth.addChangeListener(this::fire);
    }

    /**
     * The crop box of the sliders and, when it is on, the plane through the point {@code depth} along the view
     * direction {@code f} from the look-at point, keeping what lies beyond it: {@code −f·x ≤ −depth}.
     * @param camera the view's camera, whose direction the plane faces
     * @return the clipping
     */
    public Clipping clipping(Camera camera) {
        double[] lo = new double[3], hi = new double[3];
        for (int axis = 0; axis < 3; axis++) {
            double a = crop[2 * axis].getValue(), b = crop[2 * axis + 1].getValue();
            lo[axis] = Math.min(a, b);
            hi[axis] = Math.max(a, b);
            if (hi[axis] - lo[axis] < THINNEST) {
                hi[axis] = Math.min(1, lo[axis] + THINNEST);
                lo[axis] = hi[axis] - THINNEST;
            }
        }
        List<ClipPlane> planes =
                plane.isSelected() ? List.of(new ClipPlane(camera.forward().times(-1), -depth.getValue())) : List.of();
        return new Clipping(new Vec3(lo[0], lo[1], lo[2]), new Vec3(hi[0], hi[1], hi[2]), planes);
    }

    /**
     * Calls {@code l} on the EDT after every edit.
     * @param l the listener
     */
    public void addChangeListener(ChangeListener l) {
        listenerList.add(ChangeListener.class, l);
    }

    private void fire(ChangeEvent e) {
        for (ChangeListener l : listenerList.getListeners(ChangeListener.class)) l.stateChanged(e);
    }

    /** The sliders in the order X0 X1 Y0 Y1 Z0 Z1, the plane's switch and depth, for tests. */
    FloatSlider cropSlider(int i) {
        return crop[i];
    }

    JCheckBox planeSwitch() {
        return plane;
    }

    FloatSlider planeDepth() {
        return depth;
    }
}
