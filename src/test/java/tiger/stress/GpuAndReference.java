package tiger.stress;

import com.jogamp.opengl.GL3ES3;
import tiger.render.ReferenceRenderer;
import tiger.render.RenderSettings;
import tiger.render.VolumeRenderer;
import tiger.render.VolumeTexture;
import tiger.volume.Volume;

/**
 * One volume uploaded once, with its GPU renderer and its CPU reference, for cases that render it at many settings
 * (a renderer compiles a shader per variant, which costs more than a small frame). GL thread only; {@link #dispose}
 * frees everything it made.
 */
final class GpuAndReference {
    private final VolumeTexture texture;
    private final VolumeRenderer renderer;
    private final ReferenceRenderer reference;

    GpuAndReference(GL3ES3 gl, Volume volume) {
        texture = new VolumeTexture(volume);
        texture.upload(gl);
        try {
            renderer = new VolumeRenderer(gl, texture);
            renderer.countRays(true); // the stress tests read the sample counts
        } catch (RuntimeException e) {
            texture.dispose(gl);
            throw e;
        }
        reference = new ReferenceRenderer(volume);
    }

    /** Renders {@code s} on the GPU and the CPU. */
    RenderComparison compare(GL3ES3 gl, String label, RenderSettings s) {
        renderer.render(gl, s);
        return RenderComparison.of(label, renderer.image(gl), renderer.rgb(gl), reference.render(s));
    }

    /** Uploads {@code volume}, compares one frame and frees the GL objects again. */
    static RenderComparison compareOnce(GL3ES3 gl, String label, Volume volume, RenderSettings s) {
        GpuAndReference both = new GpuAndReference(gl, volume);
        try {
            return both.compare(gl, label, s);
        } finally {
            both.dispose(gl);
        }
    }

    VolumeRenderer renderer() {
        return renderer;
    }

    ReferenceRenderer reference() {
        return reference;
    }

    void dispose(GL3ES3 gl) {
        renderer.dispose(gl);
        texture.dispose(gl);
    }
}
