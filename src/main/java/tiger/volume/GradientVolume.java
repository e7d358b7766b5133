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
 * up instead of differencing on the fly. The gradient is docs/rendering.md section 2's: the central difference of the
 * normalized value one voxel away along each axis, in voxel-index units, with edge voxels clamped.
 *
 * <p>Each voxel holds four signed 16-bit little-endian values, RGBA in texture terms (a signed normalized
 * texture), each {@code round(32767·x)}: xyz is the gradient over the largest magnitude, {@code g/gmax}, and w its
 * magnitude {@code |g|/gmax} (all 0 when {@code gmax = 0}; a zero gradient is stored exactly). The gradient is
 * stored as a vector because interpolating it is the contract's gradient at any point: central differences and
 * trilinear reconstruction are both linear, and a shift by one voxel keeps the interpolation weights (at the edges
 * too), so a filtered lookup differs from the definition by the 16-bit quantization alone. (Interpolating a unit
 * direction and a magnitude instead shortened no vector, which left the 2D TF an error floor of 6/255 on CThead.)
 *
 * <p>Outside the voxel centres the texture's own clamping would differ: in the outer half voxel the definition
 * differences an interpolated value and the clamped edge value, so the component across the face falls linearly
 * to half the edge voxel's at the face, while the components along it stay. So the grid carries one ghost layer
 * around the volume, {@code (nx + 2)·(ny + 2)·(nz + 2)} voxels, X fastest: a ghost voxel repeats its nearest
 * voxel's gradient with the components across the faces it lies beyond set to 0, which makes the filtered
 * lookup that linear fall. Sample it at {@code (p·n + 1)/(n + 2)} per axis. Immutable; holds no GL handle.
 */
public final class GradientVolume {
    /** Values per voxel: the gradient's x, y, z over gmax, and its magnitude over gmax. */
    public static final int CHANNELS = 4;

    private static final int VOXEL_BYTES = CHANNELS * Short.BYTES;
    private static final double FULL_SCALE = 32767;

    private final int nx, ny, nz;
    private final ValueRange range;
    private final double gmax;
    private final ByteBuffer data;

    private GradientVolume(int nx, int ny, int nz, ValueRange range, double gmax, ByteBuffer data) {
        this.nx = nx;
        this.ny = ny;
        this.nz = nz;
        this.range = range;
        this.gmax = gmax;
        this.data = data;
    }

    /**
     * {@link #compute(Volume, ValueRange, TaskProgress)} without progress or cancellation.
     * @param volume the volume
     * @param range the value range it is normalized with
     * @return the gradients
     */
    public static GradientVolume compute(Volume volume, ValueRange range) {
        return compute(volume, range, TaskProgress.NONE);
    }

    /**
     * Computes the gradients of {@code volume} normalized by {@code range}, in parallel over slices and in two
     * passes: the largest magnitude {@code gmax} first (stage {@code "gradient maximum"}), then the encoding
     * (stage {@code "gradient encoding"}).
     * @param volume the volume
     * @param range the value range it is normalized with
     * @param progress where progress goes and cancellation comes from
     * @return the gradients
     * @throws CancellationException    when {@code progress} reports a cancellation; nothing is kept
     * @throws IllegalArgumentException when the gradients would exceed the 2 GiB one buffer holds
     */
    public static GradientVolume compute(Volume volume, ValueRange range, TaskProgress progress) {
        Objects.requireNonNull(range);
        int nx = volume.nx(), ny = volume.ny(), nz = volume.nz();
        long bytes = (long) (nx + 2) * (ny + 2) * (nz + 2) * VOXEL_BYTES;
        if (bytes > Integer.MAX_VALUE) {
            throw new IllegalArgumentException(
                    "gradients of " + volume + " need " + bytes + " bytes, more than the 2 GiB one buffer holds");
        }
        double gmax = maxMagnitude(volume, range, progress);
        ByteBuffer data = ByteBuffer.allocateDirect((int) bytes).order(ByteOrder.LITTLE_ENDIAN);
        GradientVolume result = new GradientVolume(nx, ny, nz, range, gmax, data);
        forEachSlice(volume, range, "gradient encoding", progress, (k, below, slice, above) -> {
            double[] g = new double[3];
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    gradient(below, slice, above, i, j, nx, ny, g);
                    result.put(i, j, k, g);
                }
            }
        });
        result.fillGhosts();
        return result;
    }

    /** Stores gradient {@code g} at voxel (i, j, k), −1..n on each axis: over gmax, with its magnitude. */
    private void put(int i, int j, int k, double[] g) {
        int at = offset(i, j, k, 0);
        double length = Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        for (int c = 0; c < 3; c++) data.putShort(at + 2 * c, quantize(gmax == 0 ? 0 : g[c] / gmax));
        data.putShort(at + 6, quantize(gmax == 0 ? 0 : length / gmax));
    }

    /** The ghost layer: each ghost voxel is its nearest voxel with the components across the faces beyond it 0. */
    private void fillGhosts() {
        double[] g = new double[3];
        int[] n = {nx, ny, nz}, at = new int[3], near = new int[3];
        for (int k = -1; k <= nz; k++) {
            for (int j = -1; j <= ny; j++) {
                boolean ghostRow = j < 0 || j >= ny || k < 0 || k >= nz;
                // a row inside the volume has ghosts at its two ends only
                for (int i = -1; i <= nx; i = ghostRow || i == nx ? i + 1 : nx) {
                    at[0] = i;
                    at[1] = j;
                    at[2] = k;
                    for (int axis = 0; axis < 3; axis++) near[axis] = Math.max(0, Math.min(n[axis] - 1, at[axis]));
                    for (int c = 0; c < 3; c++) {
                        g[c] = at[c] != near[c] ? 0 : texel(near[0], near[1], near[2], c) / FULL_SCALE * gmax;
                    }
                    put(i, j, k, g);
                }
            }
        }
    }

    private int offset(int i, int j, int k, int c) {
        long voxel = (i + 1) + (long) (nx + 2) * ((j + 1) + (long) (ny + 2) * (k + 1));
        return Math.toIntExact(voxel * VOXEL_BYTES + 2L * c);
    }

    /**
     * {@code gmax}, the largest gradient magnitude over all voxel centres (docs/rendering.md section 2), without
     * keeping the gradients: one parallel pass over the slices (stage {@code "gradient maximum"}).
     * @param volume the volume
     * @param range the value range it is normalized with
     * @param progress where progress goes and cancellation comes from
     * @return gmax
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

    /** {@return the volume's size along x, in voxels} */
    public int nx() {
        return nx;
    }
    /** {@return the volume's size along y, in voxels} */
    public int ny() {
        return ny;
    }
    /** {@return the volume's size along z, in voxels} */
    public int nz() {
        return nz;
    }

    /** {@return the range the gradients were normalized with} */
    public ValueRange range() {
        return range;
    }

    /** {@return the largest gradient magnitude over all voxel centres, in normalized value per voxel} */
    public double gmax() {
        return gmax;
    }

    /** {@return the grid's size along x, ghost layer included: the volume's plus 2} */
    public int gridX() {
        return nx + 2;
    }
    /** {@return the grid's size along y, ghost layer included} */
    public int gridY() {
        return ny + 2;
    }
    /** {@return the grid's size along z, ghost layer included} */
    public int gridZ() {
        return nz + 2;
    }

    /** {@return the bytes the grid holds} */
    public long byteCount() {
        return (long) gridX() * gridY() * gridZ() * VOXEL_BYTES;
    }

    /**
     * A read-only little-endian view of the grid's texels, ghost layer included, {@link #CHANNELS} signed shorts per
     * voxel, positioned at 0.
     * @return the view
     */
    public ByteBuffer data() {
        return data.asReadOnlyBuffer().order(ByteOrder.LITTLE_ENDIAN);
    }

    /**
     * The stored value −32767..32767 of channel {@code c} (0..3: g/gmax along x, y, z; |g|/gmax) of voxel (i, j, k),
     * each from −1 to n: −1 and n are the ghost layer.
     * @param i the x index, −1 to nx
     * @param j the y index, −1 to ny
     * @param k the z index, −1 to nz
     * @param c the channel, 0 to 3
     * @return the stored value
     */
    public int texel(int i, int j, int k, int c) {
        return data.getShort(offset(i, j, k, c));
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

    /** {@code x} in [−1, 1] as a signed normalized short. */
    private static short quantize(double x) {
        return (short) Math.round(FULL_SCALE * x);
    }
}
