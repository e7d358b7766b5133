package tiger.render;

import java.util.List;
import tiger.math.Vec3;

/**
 * What docs/rendering.md section 8 keeps of the volume: an axis-aligned crop box {@code [c_0, c_1]} in texture
 * coordinates and up to {@link #MAX_PLANES} clip half-spaces in world coordinates. A ray's segment is its part
 * inside the volume's box, the crop box and every half-space; sampling and compositing then apply to that segment.
 *
 * @param cropMin {@code c_0}, each coordinate in [0, 1)
 * @param cropMax {@code c_1}, each coordinate above {@code c_0}'s and at most 1
 * @param planes  the clip half-spaces, at most {@link #MAX_PLANES}
 */
public record Clipping(Vec3 cropMin, Vec3 cropMax, List<ClipPlane> planes) {
    /** The most clip planes a frame takes (the shader keeps room for this many). */
    public static final int MAX_PLANES = 6;
    /** The whole volume, no planes: the contract's picture without section 8. */
    public static final Clipping NONE = new Clipping(Vec3.ZERO, new Vec3(1, 1, 1), List.of());

    /**
     * Checks the crop box and the number of planes; copies the planes.
     * @param cropMin {@code c_0}, each coordinate in [0, 1)
     * @param cropMax {@code c_1}, each coordinate above {@code c_0}'s and at most 1
     * @param planes the clip half-spaces, at most {@link #MAX_PLANES}
     * @throws IllegalArgumentException when the box is empty or leaves [0, 1]³, or there are too many planes
     */
    public Clipping {
        planes = List.copyOf(planes);
        for (int axis = 0; axis < 3; axis++) {
            double lo = cropMin.get(axis), hi = cropMax.get(axis);
            if (!(lo >= 0 && lo < hi && hi <= 1)) {
                throw new IllegalArgumentException(
                        "the crop box along " + "XYZ".charAt(axis) + " must satisfy 0 <= " + "XYZ".charAt(axis) + "0 < "
                                + "XYZ".charAt(axis) + "1 <= 1 (texture coordinates), got " + lo + " " + hi);
            }
        }
        if (planes.size() > MAX_PLANES) {
            throw new IllegalArgumentException("at most " + MAX_PLANES + " clip planes, got " + planes.size());
        }
    }

    /**
     * {@return the crop box {@code [min, max]} in texture coordinates, the planes kept}
     * @param min the new {@code c_0}
     * @param max the new {@code c_1}
     */
    public Clipping withCrop(Vec3 min, Vec3 max) {
        return new Clipping(min, max, planes);
    }

    /**
     * {@return these clip planes, the crop box kept}
     * @param planes the new clip half-spaces, at most {@link #MAX_PLANES}
     */
    public Clipping withPlanes(List<ClipPlane> planes) {
        return new Clipping(cropMin, cropMax, planes);
    }

    /** {@return whether the crop box is the whole volume} */
    public boolean cropsNothing() {
        return cropMin.equals(NONE.cropMin) && cropMax.equals(NONE.cropMax);
    }
}
