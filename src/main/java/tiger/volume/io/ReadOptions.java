package tiger.volume.io;

import java.nio.ByteOrder;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.function.BooleanSupplier;
import tiger.volume.ProgressListener;
import tiger.volume.TaskProgress;
import tiger.volume.VoxelType;

/**
 * How to read a volume: what headerless data cannot say about itself, what to do with NaN and infinite voxels,
 * and whom to tell about progress. Immutable; {@link #defaults()} suits every format that has a header.
 *
 * <p>The readers' messages name these options as the command line spells them, for its users and the API's
 * alike: {@code --raw} is {@link Builder#raw}, {@code --slices} {@link Builder#slices}, {@code --replace-nan}
 * {@link Builder#replaceNonFinite}, {@code --series} {@link Builder#series}, {@code --frame} {@link Builder#frame}
 * and {@code --level} {@link Builder#level}.
 */
public final class ReadOptions {
    private static final ReadOptions DEFAULTS = builder().build();

    private final RawLayout raw;
    private final SliceRange slices;
    private final Double nonFiniteReplacement;
    private final String series;
    private final int frame;
    private final int level;
    private final ProgressListener listener;
    private final BooleanSupplier cancelled;

    private ReadOptions(Builder b) {
        this.raw = b.raw;
        this.slices = b.slices;
        this.nonFiniteReplacement = b.nonFiniteReplacement;
        this.series = b.series;
        this.frame = b.frame;
        this.level = b.level;
        this.listener = b.listener;
        this.cancelled = b.cancelled;
    }

    /** {@return the options of a self-describing file: no layout, no slices, NaN fails, no progress} */
    public static ReadOptions defaults() {
        return DEFAULTS;
    }

    /** {@return a builder with no options set} */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * {@return the layout of headerless data (a raw file or a series of raw slices); also the spacing of image slices}
     */
    public Optional<RawLayout> raw() {
        return Optional.ofNullable(raw);
    }

    /** {@return the index range of a slice series} */
    public Optional<SliceRange> slices() {
        return Optional.ofNullable(slices);
    }

    /** {@return the value that replaces NaN and infinite voxels; without one, such a voxel fails the read} */
    public OptionalDouble nonFiniteReplacement() {
        return nonFiniteReplacement == null ? OptionalDouble.empty() : OptionalDouble.of(nonFiniteReplacement);
    }

    /** {@return the DICOM series to read from a folder that holds several; without one, the largest} */
    public Optional<String> series() {
        return Optional.ofNullable(series);
    }

    /** {@return the time point (frame) to read of a 4D file; 0 unless asked} */
    public int frame() {
        return frame;
    }

    /** {@return the resolution level to read of a multi-resolution store (OME-Zarr), 0 the finest; 0 unless asked} */
    public int level() {
        return level;
    }

    /** {@return the listener and cancellation flag, as a read consults them} */
    public TaskProgress progress() {
        return new TaskProgress(listener, cancelled);
    }

    /** Collects read options; every one is optional. */
    public static final class Builder {
        private RawLayout raw;
        private SliceRange slices;
        private Double nonFiniteReplacement;
        private String series;
        private int frame;
        private int level;
        private ProgressListener listener = ProgressListener.NONE;
        private BooleanSupplier cancelled = () -> false;

        private Builder() {}

        /**
         * Reads headerless data with this layout; {@code nz = 0} counts the slices from the data.
         * @param nx the size along x
         * @param ny the size along y
         * @param nz the size along z, or 0
         * @param type the stored voxel type
         * @param order the byte order
         * @param sx spacing along x
         * @param sy spacing along y
         * @param sz spacing along z
         * @return this builder
         */
        public Builder raw(int nx, int ny, int nz, VoxelType type, ByteOrder order, double sx, double sy, double sz) {
            this.raw = new RawLayout(nx, ny, nz, type, order, sx, sy, sz);
            return this;
        }

        /**
         * Reads the files of a slice series numbered {@code first} to {@code last}, both included.
         * @param first the first file's number
         * @param last the last file's number
         * @return this builder
         */
        public Builder slices(int first, int last) {
            this.slices = new SliceRange(first, last);
            return this;
        }

        /**
         * Replaces NaN and infinite voxels with {@code value} instead of failing the read.
         * @param value the replacement, finite
         * @return this builder
         */
        public Builder replaceNonFinite(double value) {
            if (!Double.isFinite(value)) throw new IllegalArgumentException("replacement must be finite, got " + value);
            this.nonFiniteReplacement = value;
            return this;
        }

        /**
         * Reads the DICOM series of this Series Instance UID from a folder that holds several.
         * @param uid the Series Instance UID
         * @return this builder
         */
        public Builder series(String uid) {
            this.series = Objects.requireNonNull(uid);
            return this;
        }

        /**
         * Reads time point {@code t} (from 0) of a 4D file: a NIfTI with dim[4] > 1, a MINC 1 image with a time
         * dimension, a DICOM series that repeats positions.
         * @param t the time point, from 0
         * @return this builder
         */
        public Builder frame(int t) {
            if (t < 0) throw new IllegalArgumentException("frame must be 0 or more, got " + t);
            this.frame = t;
            return this;
        }

        /**
         * Reads level {@code n} of a multi-resolution store (OME-Zarr), 0 the finest.
         * @param n the level, from 0
         * @return this builder
         */
        public Builder level(int n) {
            if (n < 0) throw new IllegalArgumentException("level must be 0 or more, got " + n);
            this.level = n;
            return this;
        }

        /**
         * Reports the read's progress to {@code listener}, from the reading thread.
         * @param listener the listener
         * @return this builder
         */
        public Builder progress(ProgressListener listener) {
            this.listener = Objects.requireNonNull(listener);
            return this;
        }

        /**
         * Polls {@code cancelled} while reading; once it returns true the read throws
         * {@link java.util.concurrent.CancellationException} and keeps nothing.
         * @param cancelled the flag to poll
         * @return this builder
         */
        public Builder cancelled(BooleanSupplier cancelled) {
            this.cancelled = Objects.requireNonNull(cancelled);
            return this;
        }

        /** {@return the options} */
        public ReadOptions build() {
            return new ReadOptions(this);
        }
    }
}
