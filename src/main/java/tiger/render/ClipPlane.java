package tiger.render;

import tiger.math.Vec3;

/**
 * A clip plane of docs/rendering.md section 8: the half-space {@code {x : n·x ≤ e}} of the world that is kept. The
 * normal need not be unit length (the half-space is the same at any scale); it points out of the kept side.
 *
 * @param normal {@code n}, finite and not zero
 * @param offset {@code e}, finite
 */
public record ClipPlane(Vec3 normal, double offset) {
    /**
     * Checks that the normal is finite and not zero and the offset finite.
     * @param normal {@code n}, finite and not zero
     * @param offset {@code e}, finite
     * @throws IllegalArgumentException when either is not
     */
    public ClipPlane {
        if (!Double.isFinite(normal.x())
                || !Double.isFinite(normal.y())
                || !Double.isFinite(normal.z())
                || normal.dot(normal) == 0
                || !Double.isFinite(offset)) {
            throw new IllegalArgumentException(
                    "a clip plane needs a finite, non-zero normal NX NY NZ and a finite E, got " + normal.x() + " "
                            + normal.y() + " " + normal.z() + " " + offset);
        }
    }

    /**
     * {@return whether world point {@code x} is kept, {@code n·x ≤ e}}
     * @param x the point in world coordinates
     */
    public boolean keeps(Vec3 x) {
        return normal.dot(x) <= offset;
    }
}
