package tiger.ui;

import com.jogamp.opengl.GL3ES3;
import java.awt.BorderLayout;
import java.awt.FlowLayout;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import tiger.core.Framebuffer;
import tiger.core.GLScene;
import tiger.core.SwingGLView;
import tiger.render.SliceAxis;
import tiger.render.SliceEffect;
import tiger.render.VolumeTexture;
import tiger.volume.Volume;

/**
 * One slice of the volume as stored, on the GPU (the thesis's Texture3DExample): an axis and a {@link FloatSlider}
 * for the position, in voxels; between two slices the texture interpolates. The slice is drawn at its own size,
 * centred. EDT only; the GL work happens in the view's scene.
 *
 * @serial exclude
 */
public final class SliceViewerPanel extends JPanel {
    private static final long serialVersionUID = 1L;

    private final JComboBox<SliceAxis> axis = new JComboBox<>(SliceAxis.values());
    private final FloatSlider position = new FloatSlider(0, 1, 0);
    private final SwingGLView glView;
    private final transient Scene scene = new Scene();

    /**
     * A slice view of {@code volume}, across z at its middle slice; on the EDT.
     * @param volume the volume
     */
    public SliceViewerPanel(Volume volume) {
        super(new BorderLayout());
        glView = new SwingGLView(scene);
        JPanel controls = new JPanel(new FlowLayout(FlowLayout.LEFT));
        controls.add(new JLabel("Axis"));
        controls.add(axis);
        controls.add(new JLabel("Slice"));
        position.setFractionDigits(1);
        controls.add(position);
        add(glView, BorderLayout.CENTER);
        add(controls, BorderLayout.SOUTH);
        axis.setSelectedItem(SliceAxis.Z);
        axis.addActionListener(e -> {
            updateRange();
            changed();
        });
        position.addChangeListener(e -> changed());
        setVolume(volume);
    }

    /**
     * Shows slices of another volume, starting at its middle slice along the current axis; on the EDT.
     * @param v the volume
     */
    public void setVolume(Volume v) {
        scene.volume = v;
        updateRange();
        changed();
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
        scene.axis = (SliceAxis) axis.getSelectedItem();
        scene.position = position.getValue();
        glView.requestFrame();
    }

    /** Uploads the volume when it changes and draws the chosen slice; GL thread. */
    private static final class Scene implements GLScene {
        volatile Volume volume;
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
