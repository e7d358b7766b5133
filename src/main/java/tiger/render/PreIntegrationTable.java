package tiger.render;

import java.util.stream.IntStream;
import tiger.math.Rgba;
import tiger.tf.TransferFunctionImage;

/**
 * The pre-integrated colour and opacity of a ray piece of length {@code Δ = s·δ} whose normalized value runs linearly
 * from {@code v_front} (the end nearer the eye) to {@code v_back}, for one 1D TF, on a {@code size × size} grid of
 * both values ({@code v = i/(size − 1)}), bilinear between the grid's nodes. It integrates the contract's continuous
 * model (docs/rendering.md section 4) over the piece, self-attenuation included: {@code C = ∫ c κ e^(−∫κ)} and
 * {@code A = 1 − e^(−∫κ)} with {@code κ = −ln(1 − α)/δ}. The integral is evaluated in double by marching the
 * piece in {@value #CELLS_PER_NODE} cells per node interval, each with the TF at its midpoint value and its own
 * exact {@code e^(−κ·length)}, which converges as the square of the cell width; a piece of constant value is
 * exact. The GPU renderer uploads {@link #texels} and filters them as {@link #piece} does; immutable.
 * <p>
 * A ray's pieces are of the table's {@code Δ} but its last, which ends at the exit point: that piece, of
 * {@code Δ' = r·Δ} with {@code r ∈ (0, 1]}, keeps the table's colour {@code C/A} and takes the opacity
 * {@code 1 − (1 − A)^r}: exact for a constant value, and otherwise
 * an approximation whose error {@code PreIntegrationTableTest} measures. A piece whose values all map to zero
 * opacity is exactly zero, as empty-space skipping requires ({@link #nodeBelow}, {@link #nodeAbove}).
 */
public final class PreIntegrationTable {
    /** The table's default nodes per value axis: as many as a baked TF has texels. */
    public static final int DEFAULT_SIZE = 256;
    /** Cells of the march between two adjacent nodes: 4 a TF texel at the default size. */
    static final int CELLS_PER_NODE = 4;

    private final int size;
    private final double step;
    private final double[] table; // premultiplied colour and opacity, (back · size + front) · 4

    /**
     * Integrates {@code tf} for pieces of {@code step} voxels on the default grid.
     * @param tf the 1D TF
     * @param step the sampling step {@code s} in voxels, the piece length {@code Δ = s·δ}
     * @return the table
     */
    public static PreIntegrationTable of(TransferFunctionImage tf, double step) {
        return new PreIntegrationTable(tf, step, DEFAULT_SIZE);
    }

    /**
     * Integrates {@code tf} for pieces of {@code step} voxels on a {@code size × size} grid, the rows in parallel.
     * @param tf the 1D TF
     * @param step the sampling step {@code s} in voxels, positive and finite
     * @param size nodes per value axis, 2 to 4096
     * @throws IllegalArgumentException when the step or the size lies outside its range
     */
    public PreIntegrationTable(TransferFunctionImage tf, double step, int size) {
        if (!(step > 0) || Double.isInfinite(step)) {
            throw new IllegalArgumentException("step must be positive and finite, got " + step);
        }
        if (size < 2 || size > 4096) {
            throw new IllegalArgumentException("a pre-integration table has 2 to 4096 nodes a side, got " + size);
        }
        this.size = size;
        this.step = step;
        this.table = new double[size * size * 4];
        int cells = (size - 1) * CELLS_PER_NODE;
        double[] depth = new double[cells]; // -ln(1 - alpha) at each cell's midpoint: optical depth per delta
        double[] colour = new double[cells * 3];
        for (int i = 0; i < cells; i++) {
            Rgba c = tf.lookup1D((i + 0.5) / cells);
            depth[i] = c.a() >= 1 ? Double.POSITIVE_INFINITY : -Math.log1p(-c.a());
            colour[3 * i] = c.r();
            colour[3 * i + 1] = c.g();
            colour[3 * i + 2] = c.b();
        }
        // the pieces d nodes apart all have d·CELLS_PER_NODE cells of the same length: one exponential a cell for them
        IntStream.range(0, size).parallel().forEach(d -> {
            if (d == 0) {
                for (int v = 0; v < size; v++) constantPiece(tf.lookup1D((double) v / (size - 1)), v, v);
                return;
            }
            double scale = step / (d * CELLS_PER_NODE); // a cell's share of the piece, in reference steps
            double[] opacity = new double[cells];
            for (int i = 0; i < cells; i++) opacity[i] = -Math.expm1(-scale * depth[i]);
            for (int low = 0; low + d < size; low++) {
                march(opacity, colour, low, low + d);
                march(opacity, colour, low + d, low);
            }
        });
    }

    /** A piece of constant value: the midpoint rule's one sample is exact there. */
    private void constantPiece(Rgba c, int front, int back) {
        int at = (back * size + front) * 4;
        double a = c.a() >= 1 ? 1 : -Math.expm1(step * Math.log1p(-c.a()));
        table[at] = c.r() * a;
        table[at + 1] = c.g() * a;
        table[at + 2] = c.b() * a;
        table[at + 3] = a;
    }

    /** Front to back over the cells between two nodes, each cell of constant value with its opacity given. */
    private void march(double[] opacity, double[] colour, int front, int back) {
        int from = front * CELLS_PER_NODE, cells = Math.abs(back - front) * CELLS_PER_NODE;
        boolean up = back > front;
        double transmittance = 1, r = 0, g = 0, b = 0;
        for (int k = 0; k < cells && transmittance > 0; k++) {
            int i = up ? from + k : from - 1 - k;
            double w = transmittance * opacity[i];
            r += w * colour[3 * i];
            g += w * colour[3 * i + 1];
            b += w * colour[3 * i + 2];
            transmittance -= w;
        }
        int at = (back * size + front) * 4;
        table[at] = r;
        table[at + 1] = g;
        table[at + 2] = b;
        table[at + 3] = 1 - transmittance;
    }

    /**
     * Refuses a step so fine that a ray through {@code box} could need more pieces than the reference's bound
     * ({@link ReferenceRenderer#MAX_SAMPLES_PER_RAY}): pre-integration's pieces are the table's {@code Δ} long, so their
     * count cannot be clamped as the midpoint rule's is; the GPU takes the diagonal's pieces plus one as its bound.
     * @param box the volume's box
     * @param step the sampling step {@code s} in voxels
     * @throws IllegalArgumentException naming the finest {@code --step} the volume allows
     */
    static void requireFewEnoughPieces(VolumeBox box, double step) {
        double diagonal = 2 * box.halfSize().length() / box.referenceStep(); // in voxels
        if (Math.ceil(diagonal / step) + 1 <= ReferenceRenderer.MAX_SAMPLES_PER_RAY) return;
        double finest = Math.ceil(diagonal / (ReferenceRenderer.MAX_SAMPLES_PER_RAY - 1) * 1e4) / 1e4;
        throw new IllegalArgumentException("pre-integration at --step " + step + " would cut a ray through this "
                + "volume into more than " + ReferenceRenderer.MAX_SAMPLES_PER_RAY + " pieces: use --step " + finest
                + " or more, or --classification midpoint");
    }

    /** {@return the nodes per value axis} */
    public int size() {
        return size;
    }

    /** {@return the step {@code s} in voxels the table was integrated for} */
    public double step() {
        return step;
    }

    /**
     * {@return the colour (straight) and opacity of a piece of {@code ratio·Δ} from {@code front} to {@code back}:
     * the table bilinear at the two values, as a GPU's linear filter reads {@link #texels}, then scaled to the length}
     * @param front the normalized value at the end nearer the eye
     * @param back the normalized value at the far end
     * @param ratio the piece's length over the table's, {@code Δ'/Δ}, positive
     */
    public Rgba piece(double front, double back, double ratio) {
        double x = clamp(front) * (size - 1), y = clamp(back) * (size - 1);
        int i = Math.min((int) Math.floor(x), size - 2), j = Math.min((int) Math.floor(y), size - 2);
        double fx = x - i, fy = y - j;
        double[] s = new double[4];
        for (int c = 0; c < 4; c++) {
            double bottom = lerp(table[(j * size + i) * 4 + c], table[(j * size + i + 1) * 4 + c], fx);
            double top = lerp(table[((j + 1) * size + i) * 4 + c], table[((j + 1) * size + i + 1) * 4 + c], fx);
            s[c] = lerp(bottom, top, fy);
        }
        double a = s[3];
        if (!(a > 0)) return new Rgba(0, 0, 0, 0);
        double scaled = a >= 1 ? 1 : 1 - Math.pow(1 - a, ratio);
        return new Rgba(s[0] / a, s[1] / a, s[2] / a, scaled);
    }

    /**
     * {@return the table as RGBA floats for a {@code size × size} texture, front value across, back value up:
     * premultiplied colour and opacity}
     */
    public float[] texels() {
        float[] t = new float[table.length];
        for (int i = 0; i < t.length; i++) t[i] = (float) table[i];
        return t;
    }

    /**
     * {@return the largest node at or below {@code v}: a piece whose values lie in {@code [vmin, vmax]} reads only
     * table entries integrated over values in {@code [nodeBelow(vmin), nodeAbove(vmax)]}, which is zero where the
     * TF's opacity is zero over that range}
     * @param v a normalized value
     */
    public double nodeBelow(double v) {
        return Math.floor(clamp(v) * (size - 1)) / (size - 1);
    }

    /**
     * {@return the smallest node at or above {@code v}} (see {@link #nodeBelow})
     * @param v a normalized value
     */
    public double nodeAbove(double v) {
        return Math.ceil(clamp(v) * (size - 1)) / (size - 1);
    }

    private static double clamp(double v) {
        return Math.max(0, Math.min(1, v));
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }
}
