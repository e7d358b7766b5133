package tiger.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Image;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.DoubleConsumer;
import javax.swing.JPanel;
import javax.swing.SwingUtilities;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Vec3;
import tiger.render.GeometryPainter;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.tf.TransferFunctionImage;
import tiger.volume.GradientVolume;
import tiger.volume.Volume;

/**
 * The embeddable volume view: a Swing component that shows a {@link Volume} through a transfer function and lets
 * the user orbit (left drag), zoom (wheel) and pan (right or middle drag); double-click resets the view.
 * <pre>{@code
 * VolumeView view = new VolumeView(volume, TransferFunctionImage.read(Path.of("tf.png")));
 * frame.add(view);
 * }</pre>
 * <h2>Threads</h2>
 * Every method is for the EDT, and none waits for a frame. Frames render on a thread of the view's own, in an
 * offscreen GL context made when the view is added to a window and destroyed when it is removed: each change
 * posts a snapshot of the volume, gradients, model matrix and settings, which replaces a snapshot not yet started;
 * the frame in flight is finished, read back into an image, and painted on the EDT, and the render thread starts
 * the next frame once the EDT has taken this one (so a busy EDT is never sent frames it can only queue). The view
 * renders only when something changed. Every frame shown carries what it was rendered with ({@link #shownFrame()}).
 * <h2>Progressive refinement</h2>
 * On by default (docs/rendering.md section 9): while the camera, the transfer function, the step, the value range,
 * the crop box and clip planes or the iso-values change, frames are rendered with fewer pixels (then a longer step)
 * to hold a frame budget, default 50 ms ({@link #setFrameBudget}), and upsampled; once the input rests the view settles on the
 * one-shot render of the same settings, bit for bit, rendered in bands of rows of about one budget that a newer
 * request abandons unseen (so a view at rest is as quick to follow the input again as a moving one). Other changes
 * (scheme, shading, ...) show their final image at once.
 * <h2>Streaming</h2>
 * {@link #setStore} shows an OME-Zarr store out of core ({@link OutOfCoreStore}): the render thread streams its bricks
 * through a host cache with loader threads of its own, each frame sampling the level its footprint asks for and a
 * coarser one where a brick has not arrived, and renders again while bricks are on their way (as {@link
 * FrameStage#REFINING} frames) until a frame lacks none, the final one. Each frame carries the streaming state
 * ({@link ViewFrame#streaming}). Removing the view stops the loaders and frees the bricks.
 * <h2>Opaque geometry</h2>
 * {@link #setGeometry} takes the host's meshes as a {@link GeometryPainter} (docs/rendering.md section 8). It is called
 * on the render thread, never the EDT, before each frame's ray pass, with the view's GL context current, a target of
 * colour and depth bound and the frame's camera matrices and size (a progressive frame's reduced size included); the
 * rays end where the meshes are, and the volume composites over their colour. The painter must not touch Swing or
 * state the EDT changes without its own synchronization; after changing its meshes, call {@link #geometryChanged} on
 * the EDT for a new frame. Its {@code dispose} runs on the render thread when it is replaced and when the view's
 * context goes away.
 * <h2>Errors</h2>
 * A frame that fails (a GL or shader error, settings the volume cannot take) is reported once to the error
 * listeners, on the EDT, and its message is shown in the view until a frame renders again.
 *
 * @serial exclude
 */
public final class VolumeView extends JPanel {
    private static final long serialVersionUID = 1L;

    private final FramePanel panel = new FramePanel();
    private final transient List<DoubleConsumer> frameTimeListeners = new ArrayList<>();
    private final transient List<Consumer<ViewFrame>> frameListeners = new ArrayList<>();
    private final transient List<Consumer<Throwable>> errorListeners = new ArrayList<>();
    private transient FrameLoop loop;
    private transient RenderSettings settings;
    private transient Volume volume;
    private transient OutOfCoreStore store;
    private transient GradientVolume gradients;
    private transient Mat4 model = Mat4.identity();
    private transient Vec3 pan = Vec3.ZERO;
    private transient ViewFrame shown;
    private transient GeometryPainter geometry;
    private long geometryRevision;
    private boolean progressive = true;
    private double budgetMs = FrameBudget.DEFAULT_MS;

    /**
     * A view of {@code volume} with a 1D transfer function, front-to-back, the contract's default camera.
     * @param volume the volume shown
     * @param tf the 1D transfer function
     */
    public VolumeView(Volume volume, TransferFunctionImage tf) {
        this(volume, RenderSettings.builder(1, 1).transferFunction1D(tf).build());
    }

    /**
     * A view with full render settings (their size is replaced by the component's).
     * @param volume the volume shown
     * @param settings the settings to render
     */
    public VolumeView(Volume volume, RenderSettings settings) {
        super(new BorderLayout());
        this.volume = volume;
        this.settings = settings;
        add(panel, BorderLayout.CENTER);
        setPreferredSize(new Dimension(640, 640));
        CameraMouse mouse = new CameraMouse();
        panel.addMouseListener(mouse);
        panel.addMouseMotionListener(mouse);
        panel.addMouseWheelListener(mouse);
        panel.addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                requestFrame();
            }
        });
    }

    /** {@return the settings last set; each frame renders them at the component's size instead of theirs} */
    public RenderSettings settings() {
        return settings;
    }

    /**
     * Changes the settings and renders them.
     * @param s the settings
     */
    public void setSettings(RenderSettings s) {
        settings = s;
        requestFrame();
    }

    /**
     * A new 1D transfer function (a TF edit): only the TF is uploaded again.
     * @param tf the 1D transfer function
     */
    public void setTransferFunction(TransferFunctionImage tf) {
        setSettings(settings().toBuilder().transferFunction1D(tf).build());
    }

    /**
     * A new 2D transfer function over (value, normalized gradient magnitude).
     * @param tf the 2D transfer function
     */
    public void setTransferFunction2D(TransferFunctionImage tf) {
        setSettings(settings().toBuilder().transferFunction2D(tf).build());
    }

    /**
     * Shows another volume, uploaded into the same GL context at the next frame; precomputed gradients are dropped.
     * @param v the volume
     */
    public void setVolume(Volume v) {
        volume = v;
        store = null;
        gradients = null;
        requestFrame();
    }

    /**
     * Streams {@code s} out of core from the next frame on (see the class comment); {@link #volume()} is {@code small}
     * from now on, for what needs voxels in memory.
     * @param s the store
     * @param small a small volume of the same data, its coarsest level say, which the view does not render
     */
    public void setStore(OutOfCoreStore s, Volume small) {
        volume = small;
        store = s;
        gradients = null;
        requestFrame();
    }

    /** {@return the store streamed, or null when the view shows {@link #volume()}} */
    public OutOfCoreStore store() {
        return store;
    }

    /**
     * Draws the host's opaque meshes inside the volume from the next frame on (see the class comment), or none.
     * @param painter draws the meshes on the render thread, or null for none
     */
    public void setGeometry(GeometryPainter painter) {
        geometry = painter;
        geometryChanged();
    }

    /** The meshes of the painter changed: renders a new frame, which paints them again. */
    public void geometryChanged() {
        geometryRevision++;
        requestFrame();
    }

    /** {@return the volume shown} */
    public Volume volume() {
        return volume;
    }

    /**
     * Precomputed gradients for {@code GradientSource.PRECOMPUTED}, uploaded at the next frame.
     * @param g the gradients of the current volume
     */
    public void setGradients(GradientVolume g) {
        gradients = g;
        requestFrame();
    }

    /** {@return the camera of the settings} */
    public Camera camera() {
        return settings().camera();
    }

    /**
     * Moves the camera and renders.
     * @param c the camera
     */
    public void setCamera(Camera c) {
        setSettings(settings().toBuilder().camera(c).build());
    }

    /** Back to the contract's default camera, no pan. */
    public void resetView() {
        pan = Vec3.ZERO;
        model = Mat4.identity();
        setCamera(Camera.defaults().withPerspective(camera().fieldOfView()));
    }

    /**
     * Turns progressive refinement on (the default) or off; off, every frame is the final one.
     * @param on whether interactive frames are rendered cheaper first
     */
    public void setProgressive(boolean on) {
        progressive = on;
        if (loop != null) loop.setProgressive(on);
    }

    /**
     * Sets the time an interactive frame should take, in milliseconds (default 50, for the CPU rasterizer).
     * @param ms the budget in milliseconds, positive and finite
     * @throws IllegalArgumentException when {@code ms} is not
     */
    public void setFrameBudget(double ms) {
        budgetMs = FrameBudget.requireValid(ms);
        if (loop != null) loop.setBudget(ms);
    }

    /**
     * Calls {@code l} on the EDT with the render time in milliseconds of each frame shown.
     * @param l the listener
     */
    public void addFrameTimeListener(DoubleConsumer l) {
        frameTimeListeners.add(l);
    }

    /**
     * Calls {@code l} on the EDT with each frame as it is shown.
     * @param l the listener
     */
    public void addFrameListener(Consumer<ViewFrame> l) {
        frameListeners.add(l);
    }

    /**
     * Calls {@code l} on the EDT with each new error that stopped a frame (a repeat of the last one is not reported
     * again).
     * @param l the listener
     */
    public void addErrorListener(Consumer<Throwable> l) {
        errorListeners.add(l);
    }

    /** {@return the frame on screen, or null before the first} */
    public ViewFrame shownFrame() {
        return shown;
    }

    /** The component that paints the frames. */
    FramePanel framePanel() {
        return panel;
    }

    /**
     * Hands the frame on screen as an 8-bit image (null before the first) to {@code receiver}, later on the EDT.
     * @param receiver what takes the image
     */
    public void snapshot(Consumer<BufferedImage> receiver) {
        ViewFrame f = shown;
        SwingUtilities.invokeLater(() -> receiver.accept(f == null ? null : f.image()));
    }

    @Override
    public void addNotify() {
        super.addNotify();
        FrameUpload upload = new FrameUpload(panel.getGraphicsConfiguration());
        FrameLoop l = new FrameLoop(
                new FrameLoop.Listener() {
                    @Override
                    public void shown(ViewFrame frame) {
                        Image uploaded = upload.upload(frame.image());
                        // waits until the EDT has put the frame on screen: the render thread then starts no frame the
                        // EDT would only queue (nor overwrites the upload shown), and leaves a busy EDT the processor
                        // time it needs to catch up
                        try {
                            SwingUtilities.invokeAndWait(() -> show(frame, uploaded, this));
                        } catch (InterruptedException e) {
                            Thread.currentThread().interrupt();
                        } catch (java.lang.reflect.InvocationTargetException e) {
                            throw new IllegalStateException("a frame listener failed: " + e.getCause(), e.getCause());
                        }
                    }

                    @Override
                    public void failed(Throwable error) {
                        SwingUtilities.invokeLater(() -> fail(error, this));
                    }
                },
                progressive,
                budgetMs);
        loop = l;
        requestFrame();
    }

    @Override
    public void removeNotify() {
        if (loop != null) loop.close();
        loop = null;
        super.removeNotify();
    }

    private void requestFrame() {
        int w = panel.getWidth(), h = panel.getHeight();
        if (loop == null || w <= 0 || h <= 0) return;
        loop.post(new FrameRequest(
                volume, store, gradients, model, settings.toBuilder().size(w, h).build(), geometry, geometryRevision));
    }

    private void show(ViewFrame frame, Image uploaded, FrameLoop.Listener from) {
        if (loop == null || from != loop.listener()) return; // a frame of a loop already closed
        shown = frame;
        panel.showImage(frame.image(), uploaded);
        for (DoubleConsumer l : frameTimeListeners) l.accept(frame.milliseconds());
        for (Consumer<ViewFrame> l : frameListeners) l.accept(frame);
    }

    private void fail(Throwable error, FrameLoop.Listener from) {
        if (loop == null || from != loop.listener()) return;
        panel.showError(String.valueOf(error.getMessage()));
        for (Consumer<Throwable> l : errorListeners) l.accept(error);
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
                double scale = c.distance()
                        * Math.tan(Math.toRadians(c.fieldOfView()) / 2)
                        * 2
                        / Math.max(1, panel.getHeight());
                pan = pan.plus(c.right().times(dx * scale)).plus(c.up().times(-dy * scale));
                model = Mat4.translation(pan);
                requestFrame();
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
