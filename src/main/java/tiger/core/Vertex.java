package tiger.core;

/** A vertex: a position and 3D texture coordinates (s, t, r). */
public final class Vertex {
    private final float x, y, z;
    private float s, t, r;

    public Vertex(float x, float y, float z) {
        this.x = x;
        this.y = y;
        this.z = z;
    }

    /** Sets the texture coordinates; returns this vertex. */
    public Vertex setTextureCoords(float s, float t, float r) {
        this.s = s;
        this.t = t;
        this.r = r;
        return this;
    }

    public float x() { return x; }
    public float y() { return y; }
    public float z() { return z; }
    public float s() { return s; }
    public float t() { return t; }
    public float r() { return r; }
}
