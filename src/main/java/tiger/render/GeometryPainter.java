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
}
