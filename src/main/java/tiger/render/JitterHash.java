package tiger.render;

/**
 * The per-pixel jitter offset {@code j ∈ [0, 1)} of docs/rendering.md section 4, bit for bit the GLSL of
 * {@code shaders/common/hash.glsl}, so that a jittered GPU image can be compared with the CPU reference.
 * Java's {@code int} arithmetic wraps like GLSL's {@code uint}; only the shifts must be unsigned ({@code >>>}).
 */
public final class JitterHash {
    private JitterHash() {}

    /**
     * {@return the PCG hash of one 32-bit word (treated as unsigned)}
     * @param v the word
     */
    public static int pcg(int v) {
        int s = v * 747796405 + (int) 2891336453L;
        int w = ((s >>> ((s >>> 28) + 4)) ^ s) * 277803737;
        return (w >>> 22) ^ w;
    }

    /**
     * The offset of pixel {@code (px, py)}, row 0 at the <em>top</em> of the image: the top 24 bits of
     * {@code pcg(px + 65536·py + 2654435769·seed)} over 2^24, exact in a float.
     * @param px the pixel column
     * @param py the pixel row, 0 at the top
     * @param seed the seed
     * @return the offset in [0, 1)
     */
    public static double offset(int px, int py, int seed) {
        int word = px + py * 65536 + seed * (int) 2654435769L;
        return (pcg(word) >>> 8) / 16777216.0;
    }
}
