package tiger.render;

import tiger.math.Camera;

/**
 * Which resolution level a sample takes from its footprint, as raycast/bricked.glsl computes it: the height of a
 * pixel at the sample's distance {@code r} from the eye, {@code f = (2/H)·(a + (r − d)·b)} with {@code a} half the
 * view's height at the look-at distance {@code d} and {@code b} the tangent of half the vertical field of view (0
 * orthographic), against the full grid's voxel {@code δ}: level {@code floor(log2(f/δ) + bias)}, clamped to the
 * levels there are. A bias of {@link #FULL_DETAIL} takes level 0 everywhere: the exact image.
 *
 * @param atLookAt {@code a}, world units
 * @param perDistance {@code b}
 * @param eyeDistance {@code d}, world units
 * @param height the image's height {@code H} in pixels
 * @param bias added to the level before rounding down
 */
record LevelOfDetail(double atLookAt, double perDistance, double eyeDistance, int height, double bias) {
    /** The bias that keeps every sample at level 0. */
    static final double FULL_DETAIL = Double.NEGATIVE_INFINITY;

    /** The footprint of {@code camera}'s pixels in an image {@code height} pixels high. */
    static LevelOfDetail of(Camera camera, int height, double bias) {
        double d = camera.distance();
        if (camera.orthographic()) return new LevelOfDetail(camera.viewHeight() / 2, 0, d, height, bias);
        double tanHalf = Math.tan(Math.toRadians(camera.fieldOfView()) / 2);
        return new LevelOfDetail(d * tanHalf, tanHalf, d, height, bias);
    }

    /** The level for a sample {@code distance} from the eye, for a full grid of voxel {@code delta}, in [0, coarsest]. */
    int level(double distance, double delta, int coarsest) {
        double footprint = 2.0 / height * (atLookAt + (distance - eyeDistance) * perDistance);
        double l = Math.floor(Math.log(Math.max(footprint, 1e-30) / delta) / Math.log(2) + bias);
        return (int) Math.max(0, Math.min(coarsest, l));
    }
}
