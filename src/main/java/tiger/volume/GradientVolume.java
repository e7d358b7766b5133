package tiger.volume;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Objects;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.DoubleAccumulator;
import java.util.stream.IntStream;

/**
 * Precomputed gradients of a volume's normalized values at its voxel centres, for a renderer that looks gradients
 * up instead of differencing on the fly. The gradient is RENDER_CONTRACT section 2's: the central difference of the
 * normalized value one voxel away along each axis, in voxel-index units, with edge voxels clamped.
 *
 * <p>Each voxel holds four unsigned 16-bit little-endian values, RGBA in texture terms, each {@code round(65535·x)}:
 * xyz is the unit gradient direction mapped to [0, 1] ({@code d·0.5 + 0.5}; 0.5 on all three where the gradient is
 * zero, whose direction is undefined), and w is the magnitude {@code |g|/gmax} (0 everywhere when {@code gmax = 0}).
 * Immutable; holds no GL handle.
 */
public final class GradientVolume {
    /** Values per voxel: direction x, y, z and magnitude. */
    public static final int CHANNELS = 4;
    private static final int VOXEL_BYTES = CHANNELS * Short.BYTES;
    private static final double FULL_SCALE = 65535;

    private final int nx, ny, nz;
    private final ValueRange range;
    private final double gmax;
    private final ByteBuffer data;

    private GradientVolume(int nx, int ny, int nz, ValueRange range, double gmax, ByteBuffer data) {
        this.nx = nx; this.ny = ny; this.nz = nz;
        this.range = range;
        this.gmax = gmax;
        this.data = data;
    }

    /** {@link #compute(Volume, ValueRange, TaskProgress)} without progress or cancellation. */
    public static GradientVolume compute(Volume volume, ValueRange range) {
        return compute(volume, range, TaskProgress.NONE);
    }

    /**
     * Computes the gradients of {@code volume} normalized by {@code range}, in parallel over slices and in two
     * passes: the largest magnitude {@code gmax} first (stage {@code "gradient maximum"}), then the encoding
     * (stage {@code "gradient encoding"}).
     * @throws CancellationException    when {@code progress} reports a cancellation; nothing is kept
     * @throws IllegalArgumentException when the gradients would exceed the 2 GiB one buffer holds
     */
    public static GradientVolume compute(Volume volume, ValueRange range, TaskProgress progress) {
        Objects.requireNonNull(range);
        long bytes = volume.voxelCount() * VOXEL_BYTES;
        if (bytes > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("gradients of " + volume + " need " + bytes
                    + " bytes, more than the 2 GiB one buffer holds");
        }
        double gmax = maxMagnitude(volume, range, progress);
        ByteBuffer data = ByteBuffer.allocateDirect((int) bytes).order(ByteOrder.LITTLE_ENDIAN);
        forEachSlice(volume, range, "gradient encoding", progress, (k, below, slice, above) -> {
            double[] g = new double[3];
            int at = Math.toIntExact(volume.index(0, 0, k) * VOXEL_BYTES);
            for (int j = 0; j < volume.ny(); j++) {
                for (int i = 0; i < volume.nx(); i++, at += VOXEL_BYTES) {
                    double length = gradient(below, slice, above, i, j, volume.nx(), volume.ny(), g);
                    for (int c = 0; c < 3; c++) {
                        data.putShort(at + 2 * c, quantize(length == 0 ? 0.5 : g[c] / length * 0.5 + 0.5));
                    }
                    data.putShort(at + 6, quantize(gmax == 0 ? 0 : length / gmax));
                }
            }
        });
        return new GradientVolume(volume.nx(), volume.ny(), volume.nz(), range, gmax, data);
    }

    /**
     * {@code gmax}, the largest gradient magnitude over all voxel centres (RENDER_CONTRACT section 2), without
     * keeping the gradients: one parallel pass over the slices (stage {@code "gradient maximum"}).
     */
    public static double maxMagnitude(Volume volume, ValueRange range, TaskProgress progress) {
        DoubleAccumulator largest = new DoubleAccumulator(Math::max, 0);
        forEachSlice(volume, range, "gradient maximum", progress, (k, below, slice, above) -> {
            double[] g = new double[3];
            double sliceMax = 0;
            for (int j = 0; j < volume.ny(); j++) {
                for (int i = 0; i < volume.nx(); i++) {
                    sliceMax = Math.max(sliceMax, gradient(below, slice, above, i, j, volume.nx(), volume.ny(), g));
                }
            }
            largest.accumulate(sliceMax);
        });
        return largest.get();
    }

    public int nx() { return nx; }
    public int ny() { return ny; }
    public int nz() { return nz; }

    /** The range the gradients were normalized with. */
    public ValueRange range() { return range; }

    /** The largest gradient magnitude over all voxel centres, in normalized value per voxel. */
    public double gmax() { return gmax; }

    public long byteCount() { return (long) nx * ny * nz * VOXEL_BYTES; }

    /** A read-only little-endian view of the texels, {@link #CHANNELS} unsigned shorts per voxel, positioned at 0. */
    public ByteBuffer data() { return data.asReadOnlyBuffer().order(ByteOrder.LITTLE_ENDIAN); }

    /** The stored value 0..65535 of channel {@code c} (0..3: direction x, y, z, magnitude) of voxel (i, j, k). */
    public int texel(int i, int j, int k, int c) {
        long voxel = i + (long) nx * (j + (long) ny * k);
        return data.getShort(Math.toIntExact(voxel * VOXEL_BYTES + 2L * c)) & 0xFFFF;
    }

    /** Work on one slice with its normalized neighbours; below and above repeat the slice itself at the edges. */
    interface SliceWork {
        void run(int k, float[] below, float[] slice, float[] above);
    }

    /**
     * Runs {@code work} on every slice, in parallel over runs of consecutive slices; each run keeps a window of
     * three normalized slices, so that every slice is normalized about once per pass.
     */
    static void forEachSlice(Volume volume, ValueRange range, String stage, TaskProgress progress, SliceWork work) {
        int nz = volume.nz();
        int runs = Math.min(nz, 4 * ForkJoinPool.getCommonPoolParallelism());
        AtomicInteger done = new AtomicInteger();
        progress.report(stage, 0);
        IntStream.range(0, runs).parallel().forEach(run -> {
            int first = (int) ((long) nz * run / runs), end = (int) ((long) nz * (run + 1) / runs);
            float[] below = normalizedSlice(volume, range, Math.max(first - 1, 0), null);
            float[] slice = normalizedSlice(volume, range, first, null);
            float[] above = null;
            for (int k = first; k < end; k++) {
                above = normalizedSlice(volume, range, Math.min(k + 1, nz - 1), above);
                work.run(k, below, slice, above);
                float[] free = below;
                below = slice;
                slice = above;
                above = free;
                progress.report(stage, done.incrementAndGet() / (double) nz);
            }
        });
    }

    /** The normalized values of slice k, into {@code reuse} when it is given. */
    private static float[] normalizedSlice(Volume volume, ValueRange range, int k, float[] reuse) {
        int n = volume.nx() * volume.ny();
        float[] values = reuse != null ? reuse : new float[n];
        volume.storedValues(volume.index(0, 0, k), values, n);
        for (int v = 0; v < n; v++) {
            values[v] = (float) range.normalize(volume.slope() * values[v] + volume.intercept());
        }
        return values;
    }

    /** Central differences at voxel (i, j) of {@code slice}, edges clamped, into {@code g}; returns |g|. */
    static double gradient(float[] below, float[] slice, float[] above, int i, int j, int nx, int ny, double[] g) {
        int row = j * nx, at = row + i;
        g[0] = ((double) slice[row + Math.min(i + 1, nx - 1)] - slice[row + Math.max(i - 1, 0)]) * 0.5;
        g[1] = ((double) slice[Math.min(j + 1, ny - 1) * nx + i] - slice[Math.max(j - 1, 0) * nx + i]) * 0.5;
        g[2] = ((double) above[at] - below[at]) * 0.5;
        return Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    }

    private static short quantize(double unit) {
        return (short) Math.round(FULL_SCALE * unit);
    }
}
