package tiger.core;

import com.jogamp.opengl.GL3ES3;

/**
 * What a {@link SwingGLView} shows: something that renders into a framebuffer of its own on the GL thread. The
 * view calls {@link #init} whenever its context is (re)created, {@link #render} when a frame is due and
 * {@link #dispose} before the context goes away, so a scene must be able to rebuild its GL objects after a dispose.
 */
public interface GLScene {
    /**
     * Creates the scene's GL objects in a new context.
     * @param gl the context's GL, current on this thread
     */
    void init(GL3ES3 gl);

    /**
     * Renders a {@code width×height} frame and returns the target whose colour attachment 0 is shown.
     * @param gl the context's GL, current on this thread
     * @param width the frame's width in pixels
     * @param height the frame's height in pixels
     * @return the target to show
     */
    Framebuffer render(GL3ES3 gl, int width, int height);

    /**
     * Frees the scene's GL objects; the context is about to be destroyed.
     * @param gl the context's GL, current on this thread
     */
    void dispose(GL3ES3 gl);
}
