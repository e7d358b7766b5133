package tiger.ui;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.util.function.BooleanSupplier;
import tiger.core.GLErrors;
import tiger.core.GLResource;
import tiger.math.Mat4;
import tiger.render.BrickedVolume;
import tiger.render.GeometryPainter;
import tiger.render.OpaqueGeometry;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.render.RowBands;
import tiger.render.SampledVolume;
import tiger.render.Upsampler;
import tiger.render.VolumeRenderer;
import tiger.render.VolumeUpload;
import tiger.volume.GradientVolume;
import tiger.volume.Volume;

/**
 * The GL side of a {@link VolumeView}, on its render thread: the volume uploaded into a {@link VolumeRenderer}
 * (uploaded again, in the same context and renderer, when a request names another volume), or a store streamed out
 * of core, precomputed gradients,
 * the host's opaque meshes drawn into an {@link OpaqueGeometry} with each frame's settings, and an {@link Upsampler}
 * for reduced-resolution frames. A frame is an image: at the request's own size the renderer's
 * exact image, otherwise the reduced composite upsampled to it; a final frame may be rendered in bands that a newer
 * request can interrupt ({@link #renderTiled}).
 * <p>
 * A streamed store ({@link FrameRequest#store}) is a {@link StoreStream}, made when a request first names the
 * store and disposed (its loaders stopped, its atlas freed) when another volume replaces it or the scene is
 * disposed; {@link #settled} says whether the last frame lacked no brick, so that its image is the exact one of its
 * settings ({@link #streamState} for the status line).
 */
final class VolumeScene implements GLResource {
    private Volume uploaded;
    private OutOfCoreStore streamedFrom; // the store streamed, with uploaded its small volume; else null
    private StoreStream stream; // while a store streams, its texture; else null
    private GradientVolume gradients;
    private SampledVolume texture;
    private VolumeRenderer renderer;
    private Upsampler upsampler;
    private OpaqueGeometry geometry;
    private GeometryPainter painter; // the last one that drew in this context

    /** Renders {@code request} with {@code rendered} (its settings, or cheaper ones) and returns the image shown. */
    BufferedImage render(GL3ES3 gl, FrameRequest request, RenderSettings rendered) {
        prepare(gl, request, rendered);
        renderer.render(gl, rendered);
        if (stream != null) stream.frameBegun();
        GLErrors.check(gl, "the frame");
        RenderSettings shown = request.settings();
        if (rendered.width() == shown.width() && rendered.height() == shown.height()) return renderer.image(gl);
        if (upsampler == null) upsampler = new Upsampler(gl, renderer.target());
        return upsampler.image(gl, shown.width(), shown.height());
    }

    /**
     * Renders the final frame of {@code request} in bands of rows from the top, each of {@link FrameBudget#tileRows}
     * rows, waiting for each before asking {@code stop} whether to go on; returns the exact image once every band is
     * drawn (the pixels of one untiled frame, bit for bit: each ray is its own pixel's), or null, with nothing read
     * back, when {@code stop} said to abandon it. The bands' time goes into {@code budget}.
     */
    BufferedImage renderTiled(GL3ES3 gl, FrameRequest request, FrameBudget budget, BooleanSupplier stop) {
        RenderSettings s = request.settings();
        prepare(gl, request, s);
        int h = s.height(), rows = budget.tileRows(s);
        long t0 = System.nanoTime();
        int top = RowBands.render(gl, renderer, s, rows, done -> {
            if (stream != null && done <= rows) stream.frameBegun(); // after the first band
            return done == h || !stop.getAsBoolean();
        });
        boolean abandoned = top < h;
        budget.measuredBands(s, top, (System.nanoTime() - t0) / 1e6);
        GLErrors.check(gl, "the frame");
        return abandoned ? null : renderer.image(gl);
    }

    /** Uploads what {@code request} names that is not uploaded yet and draws its meshes for {@code rendered}. */
    private void prepare(GL3ES3 gl, FrameRequest request, RenderSettings rendered) {
        if (request.volume() != uploaded || request.store() != streamedFrom) {
            StoreStream nextStream = request.store() != null ? StoreStream.start(gl, request.store()) : null;
            SampledVolume next = nextStream != null
                    ? nextStream.bricks()
                    // as one texture, or as bricks beyond GL_MAX_3D_TEXTURE_SIZE or the GPU budget
                    : VolumeUpload.upload(gl, request.volume(), false, BrickedVolume.DEFAULT_GPU_BUDGET_BYTES);
            // one renderer for the scene's life: a new volume keeps its compiled shader variants
            if (renderer == null) renderer = new VolumeRenderer(gl, next);
            else renderer.setVolume(gl, next);
            freeVolume(gl);
            texture = next;
            stream = nextStream;
            uploaded = request.volume();
            streamedFrom = request.store();
            gradients = null; // setVolume freed the previous volume's
        }
        GradientVolume g = request.gradients();
        if (g != null && g != gradients) {
            renderer.setGradients(gl, g);
            gradients = g;
        }
        renderer.setModelMatrix(request.model());
        drawGeometry(gl, request, rendered);
    }

    /**
     * Draws the request's meshes with the frame's settings, or renders without them; a painter replaced by another
     * (or by none) frees its GL objects first.
     */
    private void drawGeometry(GL3ES3 gl, FrameRequest request, RenderSettings rendered) {
        GeometryPainter p = request.geometry();
        if (painter != null && painter != p) painter.dispose(gl);
        painter = p;
        if (p == null) {
            renderer.setGeometry(null);
            return;
        }
        if (geometry == null) geometry = new OpaqueGeometry();
        geometry.draw(gl, rendered, request.model(), p);
        renderer.setGeometry(geometry);
    }

    /** Stops the streamed store's loaders, if one streams, and frees the volume's textures. */
    private void freeVolume(GL3ES3 gl) {
        if (stream != null) stream.dispose(gl);
        else if (texture != null) texture.dispose(gl);
        stream = null;
        texture = null;
    }

    /** {@return whether the last frame lacked no brick (always, for a volume in memory)} */
    boolean settled() {
        return stream == null || stream.settled();
    }

    /**
     * {@return where the streamed store's bricks stand after the last frame, rendered with {@code rendered} and
     * {@code model}; null for a volume in memory}
     */
    StreamState streamState(RenderSettings rendered, Mat4 model) {
        return stream == null ? null : stream.state(rendered, model);
    }

    /** Makes the next frame draw every pass, after a frame failed half way. */
    void invalidate() {
        if (renderer != null) renderer.invalidate();
    }

    @Override
    public void dispose(GL3ES3 gl) {
        if (upsampler != null) upsampler.dispose(gl);
        if (geometry != null) geometry.dispose(gl);
        if (painter != null) painter.dispose(gl);
        if (renderer != null) renderer.dispose(gl);
        freeVolume(gl);
        upsampler = null;
        geometry = null;
        painter = null;
        renderer = null;
        uploaded = null;
        streamedFrom = null;
        gradients = null;
    }
}
