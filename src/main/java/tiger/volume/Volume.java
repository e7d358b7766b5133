package tiger.volume;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import tiger.math.Mat4;

/**
 * A scalar volume: dims, spacing, voxel type and the stored voxels in one direct little-endian buffer,
 * X fastest, then Y, then Z (docs/rendering.md section 1). Stored values {@code s} become physical values
 * {@code r = slope·s + intercept} (DICOM rescale, NIfTI scl_slope/scl_inter); {@link #min()} and {@link #max()}
 * are physical. A reader may attach what it noticed but read anyway ({@link #warnings()}) and the window its file
 * suggests ({@link #window()}), and the index-to-patient affine ({@link #affine()}, docs/rendering.md section 7) where
 * the file has one. The object holds no GL handle and is immutable apart from the buffer's contents,
 * which callers must not change.
 */
public final class Volume {
    private final int nx, ny, nz;
    private final double sx, sy, sz;
    private final VoxelType type;
    private final ByteBuffer data;
    private final double slope, intercept;
    private final double min, max;
    private final List<String> warnings;
    private final ValueRange window;
    private final Mat4 affine;

    private Volume(Builder b, double min, double max) {
        this.nx = b.nx;
        this.ny = b.ny;
        this.nz = b.nz;
        this.sx = b.sx;
        this.sy = b.sy;
        this.sz = b.sz;
        this.type = b.type;
        this.data = b.data.duplicate().order(ByteOrder.LITTLE_ENDIAN);
        this.data.clear();
        this.slope = b.slope;
        this.intercept = b.intercept;
        this.min = min;
        this.max = max;
        this.warnings = List.of();
        this.window = null;
        this.affine = null;
    }

    /** {@code v} with other notes, sharing its voxels. */
    private Volume(Volume v, List<String> warnings, ValueRange window, Mat4 affine) {
        this.nx = v.nx;
        this.ny = v.ny;
        this.nz = v.nz;
        this.sx = v.sx;
        this.sy = v.sy;
        this.sz = v.sz;
        this.type = v.type;
        this.data = v.data;
        this.slope = v.slope;
        this.intercept = v.intercept;
        this.min = v.min;
        this.max = v.max;
        this.warnings = List.copyOf(warnings);
        this.window = window;
        this.affine = affine;
    }

    /** {@return the size along x, in voxels} */
    public int nx() {
        return nx;
    }
    /** {@return the size along y, in voxels} */
    public int ny() {
        return ny;
    }
    /** {@return the size along z (the slice count)} */
    public int nz() {
        return nz;
    }
    /** {@return the voxel spacing along x} */
    public double sx() {
        return sx;
    }
    /** {@return the voxel spacing along y} */
    public double sy() {
        return sy;
    }
    /** {@return the voxel spacing along z} */
    public double sz() {
        return sz;
    }
    /** {@return the stored voxel type} */
    public VoxelType type() {
        return type;
    }
    /** {@return the rescale slope: physical = slope·stored + intercept} */
    public double slope() {
        return slope;
    }
    /** {@return the rescale intercept} */
    public double intercept() {
        return intercept;
    }

    /** {@return the smallest physical value over all voxels} */
    public double min() {
        return min;
    }

    /** {@return the largest physical value over all voxels} */
    public double max() {
        return max;
    }

    /**
     * What the reader read past but a user should know (a spacing of 0 read as 1, a scale factor ignored), worded
     * for the user and naming the field; empty for a clean read.
     * @return the warnings, unmodifiable
     */
    public List<String> warnings() {
        return warnings;
    }

    /**
     * {@return the display window the file suggests (DICOM Window Center and Width, or its VOI LUT), in physical
     * values}
     */
    public Optional<ValueRange> window() {
        return Optional.ofNullable(window);
    }

    /**
     * This volume, sharing its voxels, with {@code warnings} added to its own.
     * @param more the warnings to add
     * @return the volume with them
     */
    public Volume withWarnings(List<String> more) {
        if (more.isEmpty()) return this;
        List<String> all = new java.util.ArrayList<>(warnings);
        all.addAll(more);
        return new Volume(this, all, window, affine);
    }

    /**
     * This volume, sharing its voxels, with {@code window} as the suggested display window.
     * @param window the window, in physical values
     * @return the volume with it
     */
    public Volume withWindow(ValueRange window) {
        return new Volume(this, warnings, Objects.requireNonNull(window), affine);
    }

    /**
     * {@return the map from voxel index (i, j, k), voxel centres at integers, to patient coordinates in millimetres,
     * RAS+ (docs/rendering.md section 7); empty when the file places the volume nowhere}
     */
    public Optional<Mat4> affine() {
        return Optional.ofNullable(affine);
    }

    /**
     * This volume, sharing its voxels, placed in the patient by {@code affine}.
     * @param affine index to RAS+ millimetres
     * @return the volume with it
     */
    public Volume withAffine(Mat4 affine) {
        return new Volume(this, warnings, window, Objects.requireNonNull(affine));
    }

    /** {@return the number of voxels, {@code nx·ny·nz}} */
    public long voxelCount() {
        return (long) nx * ny * nz;
    }

    /** {@return the bytes of the stored voxels} */
    public long byteCount() {
        return voxelCount() * type.bytes();
    }

    /** {@return a read-only little-endian view of the stored voxels, positioned at 0} */
    public ByteBuffer data() {
        return data.asReadOnlyBuffer().order(ByteOrder.LITTLE_ENDIAN);
    }

    /**
     * {@return the linear index of voxel (i, j, k)}
     * @param i the x index
     * @param j the y index
     * @param k the z index
     */
    public long index(int i, int j, int k) {
        return i + (long) nx * (j + (long) ny * k);
    }

    /**
     * {@return the stored (not rescaled) value of voxel at linear index {@code n}}
     * @param n the linear index, {@link #index}
     */
    public double stored(long n) {
        return type.stored(data, Math.toIntExact(n * type.bytes()));
    }

    /**
     * Copies the stored (not rescaled) values of {@code count} voxels from linear index {@code first} on into
     * {@code dst[0..count)}; a float holds every stored type exactly but 32-bit integers beyond 2^24 and float64,
     * which round to the nearest float (see {@link VoxelType#fitsFloat}).
     * @param first the first voxel's linear index
     * @param dst where the values go
     * @param count how many voxels
     */
    public void storedValues(long first, float[] dst, int count) {
        copyStored(data, type, first, dst, count);
    }

    /**
     * {@return the physical value of voxel (i, j, k)}
     * @param i the x index
     * @param j the y index
     * @param k the z index
     */
    public double value(int i, int j, int k) {
        return slope * stored(index(i, j, k)) + intercept;
    }

    /**
     * Counts the voxels' physical values in {@code bins} equal bins spanning {@code [min(), max()]}; the maximum
     * falls in the last bin, and a constant volume counts every voxel in bin 0.
     * @param bins how many bins, positive
     * @return the counts per bin
     */
    public long[] histogram(int bins) {
        return histogram(bins, ValueRange.of(this));
    }

    /**
     * Counts the voxels' physical values in {@code bins} equal bins spanning {@code range}, values outside it in the
     * end bins (as normalization clamps them); {@code hi} falls in the last bin, and an empty range counts every
     * voxel in bin 0.
     * @param bins how many bins, positive
     * @param range the values the bins span, such as the file's {@link #window()}
     * @return the counts per bin
     */
    public long[] histogram(int bins, ValueRange range) {
        if (bins <= 0) throw new IllegalArgumentException("bins must be positive, got " + bins);
        long[] counts = new long[bins];
        double lo = range.lo(), binsPerValue = range.isEmpty() ? 0 : bins / (range.hi() - lo);
        scanStored(data, type, voxelCount(), (values, n) -> {
            for (int v = 0; v < n; v++) {
                int bin = (int) ((slope * values[v] + intercept - lo) * binsPerValue);
                counts[Math.max(0, Math.min(bins - 1, bin))]++;
            }
        });
        return counts;
    }

    @Override
    public String toString() {
        return nx + "x" + ny + "x" + nz + " " + type.label() + " spacing " + sx + "x" + sy + "x" + sz;
    }

    /**
     * {@return a builder of an {@code nx}×{@code ny}×{@code nz} volume of {@code type}}
     * @param nx the size along x, positive
     * @param ny the size along y, positive
     * @param nz the size along z (slices), positive
     * @param type the stored voxel type
     */
    public static Builder builder(int nx, int ny, int nz, VoxelType type) {
        return new Builder(nx, ny, nz, type);
    }

    /** Collects a volume's description; {@link #build} scans the voxels once for their range. */
    public static final class Builder {
        private final int nx, ny, nz;
        private final VoxelType type;
        private double sx = 1, sy = 1, sz = 1;
        private double slope = 1, intercept = 0;
        private ByteBuffer data;
        private StoredRange scanned;

        private Builder(int nx, int ny, int nz, VoxelType type) {
            if (nx <= 0 || ny <= 0 || nz <= 0) {
                throw new IllegalArgumentException("dims must be positive, got " + nx + "x" + ny + "x" + nz);
            }
            this.nx = nx;
            this.ny = ny;
            this.nz = nz;
            this.type = Objects.requireNonNull(type);
        }

        /**
         * Sets the voxel spacing (default 1, 1, 1).
         * @param sx spacing along x, positive and finite
         * @param sy spacing along y
         * @param sz spacing along z
         * @return this builder
         */
        public Builder spacing(double sx, double sy, double sz) {
            if (!(sx > 0 && sy > 0 && sz > 0)
                    || Double.isInfinite(sx)
                    || Double.isInfinite(sy)
                    || Double.isInfinite(sz)) {
                throw new IllegalArgumentException(
                        "spacing must be positive and finite, got " + sx + "x" + sy + "x" + sz);
            }
            this.sx = sx;
            this.sy = sy;
            this.sz = sz;
            return this;
        }

        /**
         * Sets the rescale to physical values (default slope 1, intercept 0).
         * @param slope finite, not 0
         * @param intercept finite
         * @return this builder
         */
        public Builder rescale(double slope, double intercept) {
            if (slope == 0 || !Double.isFinite(slope) || !Double.isFinite(intercept)) {
                throw new IllegalArgumentException(
                        "rescale must be finite with a non-zero slope, got " + slope + ", " + intercept);
            }
            this.slope = slope;
            this.intercept = intercept;
            return this;
        }

        /**
         * The stored voxels, little-endian, exactly {@code nx·ny·nz·bytes} long; the volume keeps this buffer.
         * @param data the buffer
         * @return this builder
         */
        public Builder data(ByteBuffer data) {
            long need = (long) nx * ny * nz * type.bytes();
            if (data.capacity() != need) {
                throw new IllegalArgumentException("data holds " + data.capacity() + " bytes, dims need " + need);
            }
            this.data = data;
            return this;
        }

        /**
         * Allocates a zeroed direct buffer of the right size for the caller to fill before {@link #build}.
         * @return the buffer, little-endian
         */
        public ByteBuffer allocate() {
            long need = (long) nx * ny * nz * type.bytes();
            if (need > Integer.MAX_VALUE) {
                throw new IllegalArgumentException("volume of " + need + " bytes exceeds the 2 GiB buffer limit");
            }
            data = ByteBuffer.allocateDirect((int) need).order(ByteOrder.LITTLE_ENDIAN);
            return data;
        }

        /**
         * The stored values' range, when the caller scanned the voxels as it filled them ({@link StoredRange#scan});
         * {@link #build} then takes it instead of reading the voxels again.
         * @param range the range of every voxel of {@link #data} as it will be built
         * @return this builder
         */
        public Builder storedRange(StoredRange range) {
            this.scanned = Objects.requireNonNull(range);
            return this;
        }

        /**
         * Builds the volume, scanning its voxels once for the physical range unless {@link #storedRange} gave it.
         * @return the volume
         * @throws IllegalArgumentException if a float voxel is NaN or infinite (callers report it with the file name)
         */
        public Volume build() {
            if (data == null) throw new IllegalStateException("no voxel data");
            StoredRange range = scanned != null ? scanned : scan();
            double a = slope * range.lo() + intercept, b = slope * range.hi() + intercept;
            return new Volume(this, Math.min(a, b), Math.max(a, b));
        }

        /** The stored range, in parallel over runs of voxels. */
        private StoredRange scan() {
            long count = (long) nx * ny * nz;
            int runs = (int) Math.max(
                    1, Math.min(4L * java.util.concurrent.ForkJoinPool.getCommonPoolParallelism(), count / SCAN_CHUNK));
            return java.util.stream.IntStream.range(0, runs)
                    .parallel()
                    .mapToObj(r -> {
                        long first = count * r / runs, end = count * (r + 1) / runs;
                        return StoredRange.scan(data, type, first, end - first);
                    })
                    .reduce(StoredRange::merge)
                    .orElseThrow();
        }
    }

    /** Receives stored values chunk by chunk: {@code values[0..count)}. */
    private interface StoredChunk {
        void accept(float[] values, int count);
    }

    /** Voxels converted per chunk: large enough to amortize the calls, small enough to stay in cache. */
    private static final int SCAN_CHUNK = 1 << 14;

    /** Passes the first {@code count} stored values of {@code data} to {@code chunk}, in order. */
    private static void scanStored(ByteBuffer data, VoxelType type, long count, StoredChunk chunk) {
        scanStored(data, type, 0, count, chunk);
    }

    /** Passes {@code count} stored values of {@code data} from linear index {@code from} on to {@code chunk}, in order. */
    private static void scanStored(ByteBuffer data, VoxelType type, long from, long count, StoredChunk chunk) {
        float[] values = new float[(int) Math.max(1, Math.min(SCAN_CHUNK, count))];
        for (long done = 0; done < count; done += values.length) {
            int n = (int) Math.min(values.length, count - done);
            copyStored(data, type, from + done, values, n);
            chunk.accept(values, n);
        }
    }

    private static void copyStored(ByteBuffer data, VoxelType type, long first, float[] dst, int count) {
        int at = Math.toIntExact(first * type.bytes());
        switch (type) {
            case UINT8:
                for (int v = 0; v < count; v++) dst[v] = data.get(at + v) & 0xFF;
                break;
            case INT8:
                for (int v = 0; v < count; v++) dst[v] = data.get(at + v);
                break;
            case UINT16:
                for (int v = 0; v < count; v++) dst[v] = data.getShort(at + 2 * v) & 0xFFFF;
                break;
            case INT16:
                for (int v = 0; v < count; v++) dst[v] = data.getShort(at + 2 * v);
                break;
            case INT32:
                for (int v = 0; v < count; v++) dst[v] = data.getInt(at + 4 * v);
                break;
            case UINT32:
                for (int v = 0; v < count; v++) dst[v] = data.getInt(at + 4 * v) & 0xFFFFFFFFL;
                break;
            case FLOAT32:
                for (int v = 0; v < count; v++) dst[v] = data.getFloat(at + 4 * v);
                break;
            case FLOAT64:
                for (int v = 0; v < count; v++) dst[v] = (float) data.getDouble(at + 8 * v);
                break;
            default:
                throw new AssertionError(type);
        }
    }
}
