package tiger.math;

/** An immutable 3-vector in double precision: a world point or direction of the camera and the reference renderer. */
public record Vec3(double x, double y, double z) {
    /** The zero vector, the world origin. */
    public static final Vec3 ZERO = new Vec3(0, 0, 0);

    /**
     * {@return the sum {@code this + o}}
     * @param o the vector to add
     */
    public Vec3 plus(Vec3 o) {
        return new Vec3(x + o.x, y + o.y, z + o.z);
    }

    /**
     * {@return the difference {@code this − o}}
     * @param o the vector to subtract
     */
    public Vec3 minus(Vec3 o) {
        return new Vec3(x - o.x, y - o.y, z - o.z);
    }

    /**
     * {@return this vector scaled by {@code s}}
     * @param s the factor
     */
    public Vec3 times(double s) {
        return new Vec3(x * s, y * s, z * s);
    }

    /**
     * {@return the dot product {@code this·o}}
     * @param o the other vector
     */
    public double dot(Vec3 o) {
        return x * o.x + y * o.y + z * o.z;
    }

    /**
     * {@return the cross product {@code this × o}}
     * @param o the other vector
     */
    public Vec3 cross(Vec3 o) {
        return new Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
    }

    /** {@return the Euclidean length} */
    public double length() {
        return Math.sqrt(dot(this));
    }

    /**
     * This vector scaled to unit length; the zero vector has no direction and is rejected.
     * @return the unit vector
     */
    public Vec3 normalized() {
        double len = length();
        if (!(len > 0) || Double.isInfinite(len)) {
            throw new ArithmeticException("cannot normalize " + this);
        }
        return times(1 / len);
    }

    /**
     * Component 0 (x), 1 (y) or 2 (z), for code that loops over the axes.
     * @param axis 0, 1 or 2
     * @return the component
     */
    public double get(int axis) {
        switch (axis) {
            case 0:
                return x;
            case 1:
                return y;
            case 2:
                return z;
            default:
                throw new IndexOutOfBoundsException("axis " + axis);
        }
    }
}
