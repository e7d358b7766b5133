package tiger.ui;

import com.jogamp.opengl.GL3ES3;
import tiger.core.Framebuffer;
import tiger.core.GLScene;
import tiger.math.Mat4;
import tiger.render.FrameAccount;
import tiger.render.RenderSettings;
import tiger.render.VolumeRenderer;
import tiger.render.VolumeTexture;
import tiger.volume.GradientVolume;
import tiger.volume.Volume;

import java.util.function.Consumer;

/**
 * A volume rendered by a {@link VolumeRenderer} for a {@link tiger.core.SwingGLView}. The settings, volume and
 * gradients are handed over from the EDT and picked up on the GL thread at the next frame; the GL objects are made
 * in {@link #init} and rebuilt after a context loss. Each frame's time (glFinish included) and account go to a
 * listener on the GL thread.
 */
final class VolumeScene implements GLScene {
    /** What a frame cost and did. */
    record Frame(double milliseconds, FrameAccount account) {}

    private volatile RenderSettings settings;
    private volatile Volume volume;
    private volatile GradientVolume gradientsToUpload;
    private volatile Mat4 model = Mat4.identity();
    private final Consumer<Frame> frameListener;
    private Volume uploaded;
    private GradientVolume gradients;
    private VolumeTexture texture;
    private VolumeRenderer renderer;

    VolumeScene(Volume volume, RenderSettings settings, Consumer<Frame> frameListener) {
        this.volume = volume;
        this.settings = settings;
        this.frameListener = frameListener;
    }

    void setSettings(RenderSettings s) { settings = s; }

    RenderSettings settings() { return settings; }

    void setVolume(Volume v) {
        volume = v;
        gradientsToUpload = null;
    }

    Volume volume() { return volume; }

    void setGradients(GradientVolume g) { gradientsToUpload = g; }

    void setModelMatrix(Mat4 m) { model = m; }

    @Override
    public void init(GL3ES3 gl) {
        uploaded = null; // a new context: everything is uploaded again at the first frame
        gradients = null;
    }

    @Override
    public Framebuffer render(GL3ES3 gl, int width, int height) {
        Volume v = volume;
        if (v != uploaded) {
            freeVolume(gl);
            texture = new VolumeTexture(v);
            texture.upload(gl);
            renderer = new VolumeRenderer(gl, texture);
            uploaded = v;
        }
        GradientVolume g = gradientsToUpload;
        if (g != null && g != gradients) {
            renderer.setGradients(gl, g);
            gradients = g;
        }
        renderer.setModelMatrix(model);
        long t0 = System.nanoTime();
        FrameAccount account = renderer.render(gl, settings.toBuilder().size(width, height).build());
        gl.glFinish();
        frameListener.accept(new Frame((System.nanoTime() - t0) / 1e6, account));
        return renderer.target();
    }

    /** The last frame as the contract's 8-bit image, or null before the first; GL thread only. */
    java.awt.image.BufferedImage lastImage(GL3ES3 gl) { return renderer == null ? null : renderer.image(gl); }

    private void freeVolume(GL3ES3 gl) {
        if (renderer != null) renderer.dispose(gl);
        if (texture != null) texture.dispose(gl);
        renderer = null;
        texture = null;
        gradients = null;
    }

    @Override
    public void dispose(GL3ES3 gl) {
        freeVolume(gl);
        uploaded = null;
    }
}
