package tiger.render;

import com.jogamp.opengl.GL3ES3;
import tiger.core.GLTestContext;
import tiger.volume.Volume;

/** Runs test work with a renderer of a freshly uploaded volume on the test GL context, then frees both. */
final class WithRenderer {
    private WithRenderer() {}

    /** The work, given the GL and the renderer. */
    interface Work<T> {
        T call(GL3ES3 gl, VolumeRenderer renderer) throws Exception;
    }

    static <T> T call(Volume v, Work<T> work) throws Exception {
        return GLTestContext.get().call(gl -> {
            VolumeTexture texture = new VolumeTexture(v);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                return work.call(gl, renderer);
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
        });
    }
}
