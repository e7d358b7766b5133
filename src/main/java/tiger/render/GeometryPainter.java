package tiger.render;

import com.jogamp.opengl.GL3ES3;

/**
 * The host's opaque meshes, drawn into an {@link OpaqueGeometry} before the ray pass (docs/rendering.md section 8):
 * called on the GL thread with the target bound, cleared to depth 1, the viewport set to it and the depth test on
 * ({@code GL_LESS}). Draw with {@link GeometryFrame}'s matrices, which are those of the frame's rays, and write
 * opaque colours; leave the GL state as you found it (bindings, blending, culling), the depth test apart.
 */
@FunctionalInterface
public interface GeometryPainter {
    /**
     * Draws the meshes.
     * @param gl the context's GL, current on this thread
     * @param frame the matrices and size of the frame
     */
    void paint(GL3ES3 gl, GeometryFrame frame);

    /**
     * Frees the GL objects the painter made while painting, on the GL thread, before the context it painted in goes
     * away or when it is replaced; it may be asked to paint again afterwards, in the same or a new context, and must
     * then make them again. The default holds nothing and does nothing.
     * @param gl the context's GL, current on this thread
     */
    default void dispose(GL3ES3 gl) {}
}
