package tiger.tf;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import tiger.math.Rgba;

/**
 * A 1D table's lookup (docs/rendering.md section 3) written as a few linear pieces, so that a shader can evaluate it
 * with arithmetic instead of a texture fetch. The lookup is linear between texel centres {@code (k + ½)/W} and
 * constant outside them; wherever consecutive texels lie on one line, the centres between them are no knots. A TF
 * made of control points with linear interpolation between them (every TF the editor makes) needs two knots per
 * control point at most, whatever the table's width.
 * <p>
 * The lookup is {@code start + Σᵢ clamp(v·scaleᵢ − offsetᵢ, 0, 1)·riseᵢ}: piece i ramps from its first knot to
 * its last and adds that piece's change of RGBA; flat pieces, which change nothing, are left out. It equals the
 * table's lookup to within {@link #TOLERANCE} per channel at every {@code v}: the check holds at each texel centre,
 * and both are linear between neighbouring centres. Immutable.
 */
public final class PiecewiseLinearLookup {
    /**
     * How far a texel may lie off its piece's line. Tables baked from a TF's control points are linear to float
     * rounding (about 6e-8); a table read from a PNG is quantized (8 bits: up to 2e-3) and keeps its texture.
     */
    public static final double TOLERANCE = 1e-6;
    /** Wider tables are not searched: the search is quadratic in a piece's length. */
    public static final int MAX_WIDTH = 4096;

    private final Rgba start;
    private final double[] scale, offset;
    private final List<Rgba> rise;

    private PiecewiseLinearLookup(Rgba start, double[] scale, double[] offset, List<Rgba> rise) {
        this.start = start;
        this.scale = scale;
        this.offset = offset;
        this.rise = List.copyOf(rise);
    }

    /**
     * The pieces of {@code table}'s 1D lookup, if at most {@code maxPieces} suffice; empty when more are needed or
     * the table is wider than {@link #MAX_WIDTH}.
     * @param table a 1D table
     * @param maxPieces the most pieces wanted
     * @return the pieces, or empty
     */
    public static Optional<PiecewiseLinearLookup> of(TransferFunctionImage table, int maxPieces) {
        int w = table.width();
        if (w > MAX_WIDTH) return Optional.empty();
        double[][] texel = new double[w][];
        for (int x = 0; x < w; x++) texel[x] = channels(table.lookup1D((x + 0.5) / w));
        List<int[]> pieces = new ArrayList<>(); // first and last texel of each piece that changes the RGBA
        for (int from = 0; from < w - 1; ) {
            int to = from + 1; // two neighbouring centres always make one piece
            while (to + 1 < w && collinear(texel, from, to + 1)) to++;
            if (!Arrays.equals(texel[from], texel[to])) pieces.add(new int[] {from, to}); // a flat piece adds nothing
            if (pieces.size() > maxPieces) return Optional.empty();
            from = to;
        }
        double[] scale = new double[pieces.size()], offset = new double[pieces.size()];
        List<Rgba> rise = new ArrayList<>(pieces.size());
        for (int i = 0; i < pieces.size(); i++) {
            int a = pieces.get(i)[0], b = pieces.get(i)[1];
            double ua = (a + 0.5) / w, width = (double) (b - a) / w;
            scale[i] = 1 / width;
            offset[i] = ua / width;
            rise.add(new Rgba(
                    texel[b][0] - texel[a][0],
                    texel[b][1] - texel[a][1],
                    texel[b][2] - texel[a][2],
                    texel[b][3] - texel[a][3]));
        }
        return Optional.of(new PiecewiseLinearLookup(rgba(texel[0]), scale, offset, rise));
    }

    /** Whether every texel strictly between {@code from} and {@code to} lies on the line through those two. */
    private static boolean collinear(double[][] texel, int from, int to) {
        for (int x = from + 1; x < to; x++) {
            double f = (double) (x - from) / (to - from);
            for (int c = 0; c < 4; c++) {
                double line = texel[from][c] + (texel[to][c] - texel[from][c]) * f;
                if (Math.abs(texel[x][c] - line) > TOLERANCE) return false;
            }
        }
        return true;
    }

    /** {@return how many linear pieces make the table} */
    public int pieces() {
        return scale.length;
    }

    /** {@return the RGBA at and below the first texel centre} */
    public Rgba start() {
        return start;
    }

    /**
     * {@return piece i's {@code 1/(u_b − u_a)}, from its first knot {@code a} to its last {@code b}}
     * @param i the piece, from 0
     */
    public double scale(int i) {
        return scale[i];
    }

    /**
     * {@return piece i's {@code u_a/(u_b − u_a)}}
     * @param i the piece, from 0
     */
    public double offset(int i) {
        return offset[i];
    }

    /**
     * {@return piece i's RGBA at its last knot minus that at its first}
     * @param i the piece, from 0
     */
    public Rgba rise(int i) {
        return rise.get(i);
    }

    /**
     * The lookup at {@code v}, as the shader evaluates it (in double here).
     * @param v the normalized value
     * @return straight colour and opacity
     */
    public Rgba lookup(double v) {
        double[] c = channels(start);
        for (int i = 0; i < pieces(); i++) {
            double t = Math.min(1, Math.max(0, v * scale[i] - offset[i]));
            double[] r = channels(rise.get(i));
            for (int k = 0; k < 4; k++) c[k] += t * r[k];
        }
        return rgba(c);
    }

    private static double[] channels(Rgba c) {
        return new double[] {c.r(), c.g(), c.b(), c.a()};
    }

    private static Rgba rgba(double[] c) {
        return new Rgba(c[0], c[1], c[2], c[3]);
    }
}
