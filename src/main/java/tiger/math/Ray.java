package tiger.math;

/** A ray {@code origin + t·direction} in world space, with a unit direction (docs/rendering.md section 4). */
public record Ray(Vec3 origin, Vec3 direction) {
    /**
     * {@return the point {@code origin + t·direction}}
     * @param t the ray parameter, in world units along the unit direction
     */
    public Vec3 at(double t) {
        return origin.plus(direction.times(t));
    }
}
