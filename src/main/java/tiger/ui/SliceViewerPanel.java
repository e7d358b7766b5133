package tiger.ui;

import com.jogamp.opengl.GL3ES3;
import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.util.List;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JLayer;
import javax.swing.JPanel;
import tiger.core.Framebuffer;
import tiger.core.GLScene;
import tiger.core.SwingGLView;
import tiger.render.OrientationLabels;
import tiger.render.SliceAxis;
import tiger.render.SliceEffect;
import tiger.render.SlicePlane;
import tiger.render.VolumeTexture;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * One slice of the volume as stored, on the GPU (the thesis's Texture3DExample): an axis and a {@link FloatSlider}
 * for the position, in voxels; between two slices the texture interpolates. The slice is drawn scaled to fit,
 * centred, its grey the value normalized by the volume's window ({@link Volume#window()}) or else its own range, as
 * the 3D view's. A volume with an affine has its slices' planes named (axial, coronal, sagittal, or oblique) and
 * their edges labelled with the patient directions; one without shows the index axes only. EDT only; the GL work
 * happens in the view's scene.
 *
 * @serial exclude
 */
public final class SliceViewerPanel extends JPanel {
    private static final long serialVersionUID = 1L;

    private final JComboBox<SliceAxis> axis = new JComboBox<>(SliceAxis.values());
    private final FloatSlider position = new FloatSlider(0, 1, 0);
    private final SwingGLView glView;
    private final transient Scene scene = new Scene();
    private final OrientationOverlay orientation = new OrientationOverlay();

    /**
     * A slice view of {@code volume}, across z at its middle slice; on the EDT.
     * @param volume the volume
     */
    public SliceViewerPanel(Volume volume) {
        super(new BorderLayout());
        glView = new SwingGLView(scene);
        axis.setSelectedItem(SliceAxis.Z);
        setVolume(volume); // before the axis chooser is laid out: its labels read the volume
        JPanel controls = new JPanel(new FlowLayout(FlowLayout.LEFT));
        controls.add(new JLabel("Axis"));
        axis.setName("sliceAxis");
        axis.setRenderer(new LabelRenderer<>(SliceAxis.class, this::axisLabel));
        controls.add(axis);
        controls.add(new JLabel("Slice"));
        position.setFractionDigits(1);
        controls.add(position);
        add(new JLayer<>(glView, orientation), BorderLayout.CENTER);
        add(controls, BorderLayout.SOUTH);
        axis.addActionListener(e -> {
            updateRange();
            changed();
        });
        position.addChangeListener(e -> changed());
    }

    /**
     * Shows slices of another volume, starting at its middle slice along the current axis; on the EDT.
     * @param v the volume
     */
    public void setVolume(Volume v) {
        scene.range = v.window().orElse(ValueRange.of(v));
        scene.volume = v;
        updateRange();
        changed();
        axis.repaint(); // the planes' names follow the volume's affine
    }

    /**
     * {@return how the axis chooser names {@code a}: the index axis, and for a volume with an affine the slice's
     * anatomical plane, e.g. {@code Z (axial)}, or {@code (oblique)} when it lies near none}
     * @param a the axis slices are taken across
     */
    String axisLabel(SliceAxis a) {
        return scene.volume
                .affine()
                .map(m -> a + " (" + SlicePlane.of(m, a).map(SlicePlane::label).orElse("oblique") + ")")
                .orElse(a.name());
    }

    OrientationOverlay orientation() {
        return orientation;
    }

    private void updateRange() {
        Volume v = scene.volume;
        SliceAxis a = (SliceAxis) axis.getSelectedItem();
        int n = a == SliceAxis.X ? v.nx() : a == SliceAxis.Y ? v.ny() : v.nz();
        // a slider needs a range, which a single slice has not: it then stays at 0, disabled
        position.setRange(0, Math.max(1, n - 1));
        position.setValue((n - 1) / 2.0);
        position.setEnabled(n > 1);
    }

    private void changed() {
        SliceAxis a = (SliceAxis) axis.getSelectedItem();
        scene.axis = a;
        scene.position = position.getValue();
        orientation.show(
                scene.volume.affine().map(m -> OrientationLabels.ofSlice(m, a)).orElse(null), List.of());
        glView.requestFrame();
    }

    /** Uploads the volume when it changes and draws the chosen slice; GL thread. */
    private static final class Scene implements GLScene {
        volatile Volume volume;
        volatile ValueRange range;
        volatile SliceAxis axis = SliceAxis.Z;
        volatile double position;
        private Volume uploaded;
        private VolumeTexture texture;
        private SliceEffect slice;

        @Override
        public void init(GL3ES3 gl) {
            uploaded = null;
        }

        @Override
        public Framebuffer render(GL3ES3 gl, int width, int height) {
            Volume v = volume;
            if (v != uploaded) {
                dispose(gl);
                texture = new VolumeTexture(v);
                texture.upload(gl);
                slice = new SliceEffect(gl, texture);
                uploaded = v;
            }
            slice.setRange(range);
            slice.setSlice(gl, axis, position);
            slice.render(gl);
            return slice.target();
        }

        @Override
        public void dispose(GL3ES3 gl) {
            if (slice != null) slice.dispose(gl);
            if (texture != null) texture.dispose(gl);
            slice = null;
            texture = null;
            uploaded = null;
        }
    }
}
