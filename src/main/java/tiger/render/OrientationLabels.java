package tiger.render;

import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Vec3;
import tiger.volume.PatientDirection;

/**
 * The patient directions ({@link PatientDirection}) that the four edges of an image point to, as clinical viewers
 * write them beside the picture: for the 3D view of an oriented volume (its world the display frame of
 * docs/rendering.md section 7), and for a slice as stored ({@link SliceEffect}'s layout).
 *
 * @param left where the image's left edge points
 * @param right where its right edge points
 * @param top where its top edge points
 * @param bottom where its bottom edge points
 */
public record OrientationLabels(String left, String right, String top, String bottom) {
    /**
     * {@return the edges of the 3D view through {@code camera} of a scene whose world is the display frame}
     * @param camera the view's camera
     */
    public static OrientationLabels ofView(Camera camera) {
        return of(PatientDirection.rasOfDisplay(camera.right()), PatientDirection.rasOfDisplay(camera.up()));
    }

    /**
     * The edges of a slice across {@code axis} as {@link SliceEffect} draws it: its columns run along voxel axis i
     * (j across x), its rows downwards along j (k across x and y).
     * @param affine the volume's voxel index to RAS+ millimetres
     * @param axis the axis the slice is taken across
     * @return the edges' directions
     */
    public static OrientationLabels ofSlice(Mat4 affine, SliceAxis axis) {
        int column = axis == SliceAxis.X ? 1 : 0, row = axis == SliceAxis.Z ? 1 : 2;
        return of(axisOf(affine, column), axisOf(affine, row).times(-1));
    }

    /** The voxel axis {@code i}'s direction in RAS+: the affine's column. */
    static Vec3 axisOf(Mat4 affine, int i) {
        return new Vec3(affine.get(0, i), affine.get(1, i), affine.get(2, i));
    }

    private static OrientationLabels of(Vec3 right, Vec3 up) {
        return new OrientationLabels(
                PatientDirection.of(right.times(-1)),
                PatientDirection.of(right),
                PatientDirection.of(up),
                PatientDirection.of(up.times(-1)));
    }
}
