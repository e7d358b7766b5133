package tiger.math;

/**
 * The orbit camera of docs/rendering.md section 4, immutable: it circles the world origin at azimuth {@code a} and
 * elevation {@code b} (degrees) and distance {@code d}, so the eye is {@code d·(cos b·sin a, sin b, cos b·cos a)},
 * and it looks at the origin with a perspective (vertical field of view) or an orthographic projection (view
 * height; the width follows the aspect W/H).
 *
 * <p>The CPU reference takes {@link #ray}; the GPU renderer builds the same rays from {@link #eye},
 * {@link #forward}, {@link #up} and {@link #right} as affine functions of the pixel (no matrices), which is what lets
 * the two pictures be compared pixel for pixel. {@link #view} and {@link #projection} serve rasterized geometry
 * (the colour-cube example).
 *
 * @param orthographic whether {@code viewHeight} (orthographic) or {@code fieldOfView} (perspective) applies;
 *                     the other is kept, so that switching back restores it
 */
public record Camera(
        double azimuth,
        double elevation,
        double distance,
        boolean orthographic,
        double fieldOfView,
        double viewHeight) {
    /** Default azimuth in degrees. */
    public static final double DEFAULT_AZIMUTH = 30;
    /** Default elevation in degrees. */
    public static final double DEFAULT_ELEVATION = 20;
    /** Default distance of the eye from the origin, in world units. */
    public static final double DEFAULT_DISTANCE = 3;
    /** Default vertical field of view of the perspective projection, in degrees. */
    public static final double DEFAULT_FIELD_OF_VIEW = 30;
    /** Default view height of the orthographic projection, in world units. */
    public static final double DEFAULT_VIEW_HEIGHT = 1.2;

    private static final Camera DEFAULTS = new Camera(
            DEFAULT_AZIMUTH, DEFAULT_ELEVATION, DEFAULT_DISTANCE, false, DEFAULT_FIELD_OF_VIEW, DEFAULT_VIEW_HEIGHT);

    /**
     * Checks the components: a finite azimuth, an elevation in [−90°, 90°], a positive finite distance and view
     * height, a field of view in (0°, 180°).
     * @param azimuth degrees around +y, 0 on the +z axis
     * @param elevation degrees above the xz plane, in [−90, 90]
     * @param distance from the origin, in world units
     * @param orthographic whether {@code viewHeight} or {@code fieldOfView} applies
     * @param fieldOfView the perspective vertical field of view in degrees
     * @param viewHeight the orthographic view height in world units
     */
    public Camera {
        if (!Double.isFinite(azimuth)) throw new IllegalArgumentException("azimuth must be finite, got " + azimuth);
        if (!(Math.abs(elevation) <= 90)) {
            throw new IllegalArgumentException("elevation must lie in [-90, 90] degrees, got " + elevation);
        }
        if (!(distance > 0) || Double.isInfinite(distance)) {
            throw new IllegalArgumentException("distance must be positive and finite, got " + distance);
        }
        if (!(fieldOfView > 0 && fieldOfView < 180)) {
            throw new IllegalArgumentException("field of view must lie in (0, 180) degrees, got " + fieldOfView);
        }
        if (!(viewHeight > 0) || Double.isInfinite(viewHeight)) {
            throw new IllegalArgumentException("view height must be positive and finite, got " + viewHeight);
        }
    }

    /** {@return the contract's default camera: a = 30, b = 20, d = 3, perspective with a 30° vertical field of view} */
    public static Camera defaults() {
        return DEFAULTS;
    }

    /**
     * This camera moved to another orbit position, keeping its projection.
     * @param azimuth degrees around +y
     * @param elevation degrees above the xz plane
     * @param distance from the origin
     * @return the moved camera
     */
    public Camera withOrbit(double azimuth, double elevation, double distance) {
        return new Camera(azimuth, elevation, distance, orthographic, fieldOfView, viewHeight);
    }

    /**
     * This camera with a perspective projection of the given vertical field of view in degrees.
     * @param fieldOfView degrees, in (0, 180)
     * @return the perspective camera
     */
    public Camera withPerspective(double fieldOfView) {
        return new Camera(azimuth, elevation, distance, false, fieldOfView, viewHeight);
    }

    /**
     * This camera with an orthographic projection of the given view height in world units.
     * @param viewHeight world units, positive
     * @return the orthographic camera
     */
    public Camera withOrthographic(double viewHeight) {
        return new Camera(azimuth, elevation, distance, true, fieldOfView, viewHeight);
    }

    /** {@return the eye position, {@code d·(cos b·sin a, sin b, cos b·cos a)}} */
    public Vec3 eye() {
        return towardsEye().times(distance);
    }

    /** {@return the unit view direction, from the eye to the origin} */
    public Vec3 forward() {
        return towardsEye().times(-1);
    }

    /** The unit vector from the origin to the eye. */
    private Vec3 towardsEye() {
        double a = Math.toRadians(azimuth), b = Math.toRadians(elevation);
        return new Vec3(Math.cos(b) * Math.sin(a), Math.sin(b), Math.cos(b) * Math.cos(a));
    }

    /**
     * The unit up vector: +y made orthogonal to the view direction. That is
     * {@code (−sin b·sin a, cos b, −sin b·cos a)} (the eye's derivative along b), a closed form that also gives the
     * contract's limit {@code −sign(b)·(sin a, 0, cos a)} at {@code |b| = 90°}, where +y is parallel to the view.
     * @return the unit up vector
     */
    public Vec3 up() {
        double a = Math.toRadians(azimuth), b = Math.toRadians(elevation);
        return new Vec3(-Math.sin(b) * Math.sin(a), Math.cos(b), -Math.sin(b) * Math.cos(a));
    }

    /** {@return the unit right vector of the image, {@code forward × up}} */
    public Vec3 right() {
        return forward().cross(up()).normalized();
    }

    /** {@return the view matrix: world to eye coordinates, looking at the origin with {@link #up()} up} */
    public Mat4 view() {
        return Mat4.lookAt(eye(), Vec3.ZERO, up());
    }

    /**
     * The projection for an image of aspect {@code width/height}, with the given depth range in world units.
     * @param aspect width/height, positive
     * @param near the near plane's distance from the eye
     * @param far the far plane's distance from the eye
     * @return the projection matrix
     */
    public Mat4 projection(double aspect, double near, double far) {
        if (!(aspect > 0) || Double.isInfinite(aspect)) {
            throw new IllegalArgumentException("aspect must be positive and finite, got " + aspect);
        }
        return orthographic
                ? Mat4.orthographic(viewHeight * aspect, viewHeight, near, far)
                : Mat4.perspective(fieldOfView, aspect, near, far);
    }

    /**
     * The world-space ray through the centre {@code (px + ½, py + ½)} of a pixel of a {@code width}×{@code height}
     * image, row 0 at the top (so NDC y = 1 − 2(py + ½)/H). A perspective ray starts at the eye; an orthographic
     * one starts on the plane through the eye orthogonal to the view, as the contract says.
     * @param px the pixel's column, from 0 at the left
     * @param py the pixel's row, from 0 at the top
     * @param width the image width W
     * @param height the image height H
     * @return the ray, with a unit direction
     */
    public Ray ray(int px, int py, int width, int height) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("image size must be positive, got " + width + "x" + height);
        }
        double aspect = (double) width / height;
        double ndcX = 2 * (px + 0.5) / width - 1;
        double ndcY = 1 - 2 * (py + 0.5) / height;
        Vec3 forward = forward(), up = up(), right = right();
        if (orthographic) {
            double halfHeight = viewHeight / 2;
            Vec3 origin = eye().plus(right.times(ndcX * halfHeight * aspect)).plus(up.times(ndcY * halfHeight));
            return new Ray(origin, forward);
        }
        double tanHalf = Math.tan(Math.toRadians(fieldOfView) / 2);
        Vec3 direction = forward.plus(right.times(ndcX * tanHalf * aspect)).plus(up.times(ndcY * tanHalf));
        return new Ray(eye(), direction.normalized());
    }
}
