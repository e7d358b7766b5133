package tiger.core;

/** A vertex: a position and 3D texture coordinates (s, t, r). */
public final class Vertex {
    private final float x, y, z;
    private float s, t, r;

    /**
     * A vertex at {@code (x, y, z)} with texture coordinates 0.
     * @param x position x
     * @param y position y
     * @param z position z
     */
    public Vertex(float x, float y, float z) {
        this.x = x;
        this.y = y;
        this.z = z;
    }

    /**
     * Sets the texture coordinates; returns this vertex.
     * @param s the texture coordinate s
     * @param t the texture coordinate t
     * @param r the texture coordinate r
     * @return this vertex
     */
    public Vertex setTextureCoords(float s, float t, float r) {
        this.s = s;
        this.t = t;
        this.r = r;
        return this;
    }

    /** {@return the position's x} */
    public float x() {
        return x;
    }
    /** {@return the position's y} */
    public float y() {
        return y;
    }
    /** {@return the position's z} */
    public float z() {
        return z;
    }
    /** {@return the texture coordinate s} */
    public float s() {
        return s;
    }
    /** {@return the texture coordinate t} */
    public float t() {
        return t;
    }
    /** {@return the texture coordinate r} */
    public float r() {
        return r;
    }
}
