package tiger.bench;

import com.jogamp.opengl.GL3ES3;
import tiger.core.GLResource;
import tiger.render.VolumeRenderer;
import tiger.render.VolumeTexture;
import tiger.volume.Volume;

/**
 * A volume uploaded to the GPU and a renderer of it: what an arm renders with. It owns both and frees them in
 * {@link #dispose}; made and used on the GL thread.
 */
public final class GpuScene implements GLResource {
    private final VolumeTexture texture;
    private final VolumeRenderer renderer;

    private GpuScene(VolumeTexture texture, VolumeRenderer renderer) {
        this.texture = texture;
        this.renderer = renderer;
    }

    /** Uploads {@code volume} (8-bit data as R8 when {@code eightBitAsR8}, else without loss) and makes its renderer. */
    public static GpuScene upload(GL3ES3 gl, Volume volume, boolean eightBitAsR8) {
        VolumeTexture texture = new VolumeTexture(volume, eightBitAsR8);
        texture.upload(gl);
        return new GpuScene(texture, new VolumeRenderer(gl, texture));
    }

    public VolumeRenderer renderer() {
        return renderer;
    }

    public VolumeTexture texture() {
        return texture;
    }

    @Override
    public void dispose(GL3ES3 gl) {
        renderer.dispose(gl);
        texture.dispose(gl);
    }
}
