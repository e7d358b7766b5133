package tiger.core;

import com.jogamp.opengl.GL3ES3;

/**
 * A GL object with one owner. {@link #dispose} frees it on the GL thread with its context current and zeroes the
 * handle, so calling it twice is harmless.
 */
public interface GLResource {
    /**
     * Frees the GL object; a second call does nothing.
     * @param gl the GL of the context that made it, current on this thread
     */
    void dispose(GL3ES3 gl);
}
