package tiger.render;

import tiger.math.Mat4;

/**
 * What a {@link GeometryPainter} draws one frame's meshes with: the matrices of the frame's camera, whose rays are
 * those of {@link tiger.math.Camera#ray}, and the volume box's model matrix, for meshes that move with the box.
 *
 * @param model the volume box's model matrix (identity unless the box was moved)
 * @param view world to eye coordinates, {@link tiger.math.Camera#view()}
 * @param projection eye to clip coordinates, {@link tiger.math.Camera#projection} at the frame's depth range
 * @param width the frame's width in pixels
 * @param height the frame's height in pixels
 */
public record GeometryFrame(Mat4 model, Mat4 view, Mat4 projection, int width, int height) {
    /**
     * {@return {@code projection · view · model · meshModel}, the matrix that takes a mesh's own coordinates to clip
     * space}
     * @param meshModel where the mesh sits in the box's frame (identity for a mesh already in it)
     */
    public Mat4 modelViewProjection(Mat4 meshModel) {
        return projection.times(view).times(model).times(meshModel);
    }
}
