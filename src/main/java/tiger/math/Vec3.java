package tiger.math;

/** An immutable 3-vector in double precision: a world point or direction of the camera and the reference renderer. */
public record Vec3(double x, double y, double z) {
    public static final Vec3 ZERO = new Vec3(0, 0, 0);

    public Vec3 plus(Vec3 o) { return new Vec3(x + o.x, y + o.y, z + o.z); }

    public Vec3 minus(Vec3 o) { return new Vec3(x - o.x, y - o.y, z - o.z); }

    public Vec3 times(double s) { return new Vec3(x * s, y * s, z * s); }

    public double dot(Vec3 o) { return x * o.x + y * o.y + z * o.z; }

    public Vec3 cross(Vec3 o) { return new Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x); }

    public double length() { return Math.sqrt(dot(this)); }

    /** This vector scaled to unit length; the zero vector has no direction and is rejected. */
    public Vec3 normalized() {
        double len = length();
        if (!(len > 0) || Double.isInfinite(len)) {
            throw new ArithmeticException("cannot normalize " + this);
        }
        return times(1 / len);
    }

    /** Component 0 (x), 1 (y) or 2 (z), for code that loops over the axes. */
    public double get(int axis) {
        switch (axis) {
            case 0: return x;
            case 1: return y;
            case 2: return z;
            default: throw new IndexOutOfBoundsException("axis " + axis);
        }
    }
}
