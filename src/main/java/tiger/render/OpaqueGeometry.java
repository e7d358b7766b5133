package tiger.render;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3ES3;
import java.util.Objects;
import tiger.core.Framebuffer;
import tiger.core.GLResource;
import tiger.core.TextureFormat;
import tiger.math.Camera;
import tiger.math.Mat4;

/**
 * Opaque meshes inside the volume (docs/rendering.md section 8): a colour and a depth target the host draws into
 * with the frame's camera ({@link #draw}), which {@link VolumeRenderer#setGeometry} reads so that each ray ends where
 * the meshes begin and composites over their colour. The depth range is the camera's distance ± a radius around the
 * look-at point that holds the meshes, so the depth keeps its precision where they are. Owned by the host; GL
 * thread only.
 */
public final class OpaqueGeometry implements GLResource {
    /** The default radius around the look-at point that the meshes lie in, in world units: the box with room. */
    public static final double DEFAULT_RADIUS = 2;

    private final double radius;
    private final Framebuffer target = new Framebuffer("geometry", true, TextureFormat.RGBA32F);
    private Camera camera;
    private double near, far;

    /** Opaque geometry within {@link #DEFAULT_RADIUS} of the look-at point. */
    public OpaqueGeometry() {
        this(DEFAULT_RADIUS);
    }

    /**
     * Opaque geometry within {@code radius} of the look-at point; what lies beyond is clipped away.
     * @param radius world units, positive and finite
     */
    public OpaqueGeometry(double radius) {
        if (!(radius > 0) || Double.isInfinite(radius)) {
            throw new IllegalArgumentException("geometry radius must be positive and finite, got " + radius);
        }
        this.radius = radius;
    }

    /**
     * Draws the meshes of one frame: sizes the targets to {@code settings}, clears the colour and the depth to 1
     * (no geometry), and calls {@code painter} with the frame's camera matrices. Call again whenever the meshes,
     * the camera, the model matrix or the size change; each call counts as new contents, so the next ray pass runs.
     * @param gl the context's GL, current on this thread
     * @param settings the frame's settings (their size and camera are used)
     * @param model the volume box's model matrix, as given to {@link VolumeRenderer#setModelMatrix}
     * @param painter draws the meshes
     */
    public void draw(GL3ES3 gl, RenderSettings settings, Mat4 model, GeometryPainter painter) {
        Objects.requireNonNull(painter, "painter");
        Camera c = settings.camera();
        int w = settings.width(), h = settings.height();
        double d = c.distance();
        // a perspective near plane at 0 would cost the depth all its precision
        near = Math.max(d - radius, c.orthographic() ? 0 : 1e-3 * d);
        far = d + radius;
        camera = c;
        target.resize(gl, w, h);
        target.bind(gl);
        gl.glClearBufferfv(GL3ES3.GL_COLOR, 0, new float[] {0, 0, 0, 0}, 0);
        gl.glClearBufferfv(GL3ES3.GL_DEPTH, 0, new float[] {1}, 0);
        gl.glEnable(GL.GL_DEPTH_TEST);
        gl.glDepthFunc(GL.GL_LESS);
        try {
            painter.paint(gl, new GeometryFrame(model, c.view(), c.projection((double) w / h, near, far), w, h));
        } finally {
            gl.glDisable(GL.GL_DEPTH_TEST);
            target.rendered();
            Framebuffer.bindDefault(gl);
        }
    }

    /** {@return the colour and depth target, empty before the first {@link #draw}} */
    Framebuffer target() {
        return target;
    }

    /** {@return the camera of the last {@link #draw}, or null before it} */
    Camera camera() {
        return camera;
    }

    /**
     * The map from window depth {@code z ∈ [0, 1)} back to the distance from the eye along the view direction, as
     * {@code (a, b, perspective)}: {@code a/(b − z)} for a perspective, {@code a + b·z} for an orthographic
     * projection; both invert {@link Camera#projection} at the last draw's depth range, in double.
     */
    float[] depthMapping() {
        if (camera.orthographic()) return new float[] {(float) near, (float) (far - near), 0};
        return new float[] {(float) (near * far / (far - near)), (float) (far / (far - near)), 1};
    }

    @Override
    public void dispose(GL3ES3 gl) {
        target.dispose(gl);
        camera = null;
    }
}
