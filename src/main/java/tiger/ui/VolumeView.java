package tiger.ui;

import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.core.SwingGLView;
import tiger.math.Vec3;
import tiger.render.RenderSettings;
import tiger.tf.TransferFunctionImage;
import tiger.volume.GradientVolume;
import tiger.volume.Volume;

import javax.swing.JPanel;
import javax.swing.SwingUtilities;
import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleConsumer;

/**
 * The embeddable volume view: a Swing component that shows a {@link Volume} through a transfer function and lets
 * the user orbit (left drag), zoom (wheel) and pan (right or middle drag); double-click resets the view. It renders
 * only when something changed. All methods are for the EDT.
 * <pre>{@code
 * VolumeView view = new VolumeView(volume, TransferFunctionImage.read(Path.of("tf.png")));
 * frame.add(view);
 * }</pre>
 */
public final class VolumeView extends JPanel {
    private static final long serialVersionUID = 1L;

    private final transient VolumeScene scene;
    private final SwingGLView glView;
    private final transient List<DoubleConsumer> frameTimeListeners = new ArrayList<>();
    private transient Vec3 pan = Vec3.ZERO;

    /** A view of {@code volume} with a 1D transfer function, front-to-back, the contract's default camera. */
    public VolumeView(Volume volume, TransferFunctionImage tf) {
        this(volume, RenderSettings.builder(1, 1).transferFunction1D(tf).build());
    }

    /** A view with full render settings (their size is replaced by the component's). */
    public VolumeView(Volume volume, RenderSettings settings) {
        super(new BorderLayout());
        scene = new VolumeScene(volume, settings, frame -> {
            if (frame.account().passesRun() == 0) return; // a repaint of an unchanged frame costs nothing to report
            SwingUtilities.invokeLater(() -> {
                for (DoubleConsumer l : frameTimeListeners) l.accept(frame.milliseconds());
            });
        });
        glView = new SwingGLView(scene);
        add(glView, BorderLayout.CENTER);
        setPreferredSize(new Dimension(640, 640));
        CameraMouse mouse = new CameraMouse();
        glView.surface().addMouseListener(mouse);
        glView.surface().addMouseMotionListener(mouse);
        glView.surface().addMouseWheelListener(mouse);
    }

    public RenderSettings settings() { return scene.settings(); }

    /** Changes the settings and renders them. */
    public void setSettings(RenderSettings s) {
        scene.setSettings(s);
        glView.requestFrame();
    }

    /** A new 1D transfer function (a TF edit): only the TF is uploaded again. */
    public void setTransferFunction(TransferFunctionImage tf) { setSettings(settings().toBuilder().transferFunction1D(tf).build()); }

    /** A new 2D transfer function over (value, normalized gradient magnitude). */
    public void setTransferFunction2D(TransferFunctionImage tf) { setSettings(settings().toBuilder().transferFunction2D(tf).build()); }

    /** Shows another volume (it is uploaded at the next frame). */
    public void setVolume(Volume v) {
        scene.setVolume(v);
        glView.requestFrame();
    }

    public Volume volume() { return scene.volume(); }

    /** Precomputed gradients for {@code GradientSource.PRECOMPUTED}, uploaded at the next frame. */
    public void setGradients(GradientVolume g) {
        scene.setGradients(g);
        glView.requestFrame();
    }

    public Camera camera() { return settings().camera(); }

    public void setCamera(Camera c) { setSettings(settings().toBuilder().camera(c).build()); }

    /** Back to the contract's default camera, no pan. */
    public void resetView() {
        pan = Vec3.ZERO;
        scene.setModelMatrix(Mat4.identity());
        setCamera(Camera.defaults().withPerspective(camera().fieldOfView()));
    }

    /** Called on the EDT with the time in milliseconds of each frame that rendered something. */
    public void addFrameTimeListener(DoubleConsumer l) { frameTimeListeners.add(l); }

    /** Hands the current frame as an 8-bit image to {@code receiver}, on the EDT. */
    public void snapshot(java.util.function.Consumer<java.awt.image.BufferedImage> receiver) {
        glView.invoke(gl -> {
            java.awt.image.BufferedImage image = scene.lastImage(gl);
            SwingUtilities.invokeLater(() -> receiver.accept(image));
        });
        glView.requestFrame();
    }

    private final class CameraMouse extends MouseAdapter {
        private int lastX, lastY;

        @Override
        public void mousePressed(MouseEvent e) {
            lastX = e.getX();
            lastY = e.getY();
        }

        @Override
        public void mouseClicked(MouseEvent e) {
            if (e.getClickCount() == 2 && SwingUtilities.isLeftMouseButton(e)) resetView();
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            int dx = e.getX() - lastX, dy = e.getY() - lastY;
            lastX = e.getX();
            lastY = e.getY();
            Camera c = camera();
            if (SwingUtilities.isLeftMouseButton(e)) {
                double elevation = Math.max(-89.9, Math.min(89.9, c.elevation() + dy * 0.5));
                setCamera(c.withOrbit(c.azimuth() - dx * 0.5, elevation, c.distance()));
            } else {
                // pan in the image plane: the box moves, the camera keeps looking at the origin
                double scale = c.distance() * Math.tan(Math.toRadians(c.fieldOfView()) / 2) * 2 / Math.max(1, glView.getHeight());
                pan = pan.plus(c.right().times(dx * scale)).plus(c.up().times(-dy * scale));
                scene.setModelMatrix(Mat4.translation(pan));
                glView.requestFrame();
            }
        }

        @Override
        public void mouseWheelMoved(MouseWheelEvent e) {
            Camera c = camera();
            double d = Math.max(0.05, Math.min(50, c.distance() * Math.pow(1.1, e.getPreciseWheelRotation())));
            setCamera(c.withOrbit(c.azimuth(), c.elevation(), d));
        }
    }
}
