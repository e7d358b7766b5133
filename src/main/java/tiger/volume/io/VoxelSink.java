package tiger.volume.io;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import tiger.volume.StoredRange;
import tiger.volume.TaskProgress;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * The destination of one read: the volume's direct little-endian buffer, filled in file order ({@link #read},
 * {@link #next}) or region by region from several threads at once ({@link #readAt}), and reported as it fills.
 * Bytes go from the source through one small chunk straight into the buffer, swapped on the way when the file is
 * big-endian, so no second copy of the volume is ever held. Callers check a header against the file before
 * {@link #allocate}, and make {@link #build} the last step: a read that fails or is cancelled keeps nothing.
 */
final class VoxelSink {
    /** Bytes copied per step: a multiple of every voxel size. */
    private static final int CHUNK = 1 << 16;
    /** Bytes read from a file per call when no copy is made: few calls, yet progress and cancellation often. */
    private static final int STEP = 1 << 18;

    private static final String STAGE = "reading";

    /** The file or URL that messages about the volume name. */
    private final String file;

    private final VoxelGrid grid;
    private final ReadOptions options;
    private final TaskProgress progress;
    /** Never moved: every access goes through a region of its own. */
    private final ByteBuffer buffer;
    /** Where the next sequential read goes. */
    private long cursor;
    /** Bytes read so far, from all threads. */
    private long filled;
    /** The range of the regions scanned so far ({@link #scan}), and their bytes: all of them, or it is not used. */
    private StoredRange scanned = StoredRange.empty();

    private long scannedBytes;

    private VoxelSink(String file, VoxelGrid grid, ReadOptions options, ByteBuffer buffer) {
        this.file = file;
        this.grid = grid;
        this.options = options;
        this.progress = options.progress();
        this.buffer = buffer;
    }

    /** Allocates the buffer for {@code grid}; {@code file} is the one that messages about the volume name. */
    static VoxelSink allocate(Path file, VoxelGrid grid, ReadOptions options) throws VolumeException {
        return allocate(file.toString(), grid, options);
    }

    /** Allocates the buffer for {@code grid}; {@code file} is the file or URL that messages about the volume name. */
    static VoxelSink allocate(String file, VoxelGrid grid, ReadOptions options) throws VolumeException {
        options.progress().report(STAGE, 0);
        try {
            ByteBuffer buffer =
                    ByteBuffer.allocateDirect((int) grid.byteCount()).order(ByteOrder.LITTLE_ENDIAN);
            return new VoxelSink(file, grid, options, buffer);
        } catch (OutOfMemoryError e) {
            throw new VolumeException(file, "not enough memory for the " + grid.byteCount() + " bytes of " + grid, e);
        }
    }

    VoxelGrid grid() {
        return grid;
    }

    /**
     * Reads the next {@code bytes} voxel bytes from {@code in}, stored in {@code order}. Single-threaded.
     * @param source the file {@code in} reads, named when it ends early or holds corrupt data
     */
    void read(InputStream in, long bytes, ByteOrder order, Path source) throws VolumeException {
        readAt(cursor, in, bytes, order, source);
        cursor += bytes;
    }

    /**
     * Reads {@code bytes} voxel bytes from {@code in}, stored in {@code order}, to the volume's bytes from
     * {@code offset} on. Threads may read disjoint regions at once.
     */
    void readAt(long offset, InputStream in, long bytes, ByteOrder order, Path source) throws VolumeException {
        ByteBuffer region = region(offset, bytes);
        int width = grid.type().bytes();
        if (bytes % width != 0) throw new IllegalArgumentException(bytes + " bytes are no whole number of voxels");
        boolean swap = order == ByteOrder.BIG_ENDIAN && width > 1;
        byte[] chunk = new byte[(int) Math.min(CHUNK, bytes)];
        long done = 0;
        try {
            while (done < bytes) {
                int n = (int) Math.min(chunk.length, bytes - done);
                int got = in.readNBytes(chunk, 0, n);
                if (got < n) throw truncated(source, done + got, bytes, null);
                if (swap) swapBytes(chunk, n, width);
                region.put(chunk, 0, n);
                done += n;
                advance(n);
            }
        } catch (EOFException e) {
            throw truncated(source, done, bytes, e);
        } catch (IOException e) {
            throw VolumeFiles.failure(source, e);
        }
    }

    /**
     * Reads {@code bytes} voxel bytes, stored little-endian, from {@code file} at byte {@code position} straight into
     * the volume's bytes from {@code offset} on: one copy, from the page cache to the volume, with no buffer between.
     * Threads may read disjoint regions at once.
     */
    void readAt(long offset, Path file, long position, long bytes) throws VolumeException {
        ByteBuffer region = region(offset, bytes);
        try (FileChannel channel = FileChannel.open(file)) {
            while (region.position() < bytes) {
                int done = region.position();
                region.limit((int) Math.min(bytes, done + STEP));
                int got = channel.read(region, position + done);
                if (got < 0) throw truncated(file, done, bytes, null);
                advance(got);
            }
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }

    private static VolumeException truncated(Path source, long got, long expected, EOFException cause) {
        return new VolumeException(
                source,
                "data ends after " + got + " of the " + expected
                        + " voxel bytes it should hold (truncated, or the header's dims are wrong)",
                cause);
    }

    /**
     * The next {@code bytes} of the buffer as a little-endian buffer of their own, for a decoder that fills them
     * itself (run-length slices, images); counts them as read.
     */
    ByteBuffer next(int bytes) {
        ByteBuffer region = region(cursor, bytes);
        cursor += bytes;
        advance(bytes);
        return region;
    }

    /**
     * Checks the float voxels for NaN and infinities, replacing them when the options ask, and builds the volume.
     * @throws VolumeException naming the first non-finite voxel when no replacement was asked for
     */
    Volume build(double slope, double intercept) throws VolumeException {
        if (filled != buffer.capacity()) {
            throw new IllegalStateException((buffer.capacity() - filled) + " voxel bytes never read");
        }
        if (!grid.type().isInteger()) checkFinite();
        try {
            Volume.Builder volume = Volume.builder(grid.nx(), grid.ny(), grid.nz(), grid.type())
                    .spacing(grid.sx(), grid.sy(), grid.sz())
                    .rescale(slope, intercept)
                    .data(buffer);
            if (scannedBytes == buffer.capacity()) volume.storedRange(scanned);
            return volume.build();
        } catch (IllegalArgumentException e) {
            throw new VolumeException(file, e.getMessage(), e);
        }
    }

    private void checkFinite() throws VolumeException {
        boolean wide = grid.type() == VoxelType.FLOAT64;
        int width = grid.type().bytes();
        for (int at = 0; at < buffer.capacity(); at += width) {
            double v = wide ? buffer.getDouble(at) : buffer.getFloat(at);
            if (Double.isFinite(v)) continue;
            if (options.nonFiniteReplacement().isEmpty()) {
                long n = at / width;
                long i = n % grid.nx(), j = n / grid.nx() % grid.ny(), k = n / grid.nx() / grid.ny();
                throw new VolumeException(
                        file,
                        "voxel (" + i + ", " + j + ", " + k + ") is " + v
                                + "; option --replace-nan VALUE reads such voxels as that value",
                        null);
            }
            double replacement = options.nonFiniteReplacement().getAsDouble();
            if (wide) buffer.putDouble(at, replacement);
            else buffer.putFloat(at, (float) replacement);
        }
    }

    /** Stores {@code bytes}, already decoded and little-endian, at the volume's byte {@code offset}; thread-safe for disjoint regions. */
    void put(long offset, byte[] bytes) {
        region(offset, bytes.length).put(bytes);
        advance(bytes.length);
    }

    /**
     * Scans the volume's bytes {@code [offset, offset + bytes)} for their range now, while they are in cache: they
     * hold their final values, and no other scan covers them. Once scans cover every byte, {@link #build} reads the
     * voxels no more. Integer voxels only: float ones are scanned with their NaN check at the end. Thread-safe.
     */
    void scan(long offset, long bytes) {
        VoxelType type = grid.type();
        if (!type.isInteger()) return;
        StoredRange range = StoredRange.scan(buffer, type, offset / type.bytes(), bytes / type.bytes());
        synchronized (this) {
            scanned = scanned.merge(range);
            scannedBytes += bytes;
        }
    }

    /** A little-endian view of the volume's bytes {@code [offset, offset + bytes)}, positioned at 0. */
    ByteBuffer region(long offset, long bytes) {
        if (offset < 0 || bytes < 0 || offset + bytes > buffer.capacity()) {
            throw new IllegalArgumentException(bytes + " bytes at " + offset + " do not fit the " + buffer.capacity());
        }
        return buffer.duplicate()
                .position((int) offset)
                .limit((int) (offset + bytes))
                .slice()
                .order(ByteOrder.LITTLE_ENDIAN);
    }

    /** Counts {@code n} more bytes as read and reports; synchronized so that the fractions reported only rise. */
    private synchronized void advance(long n) {
        filled += n;
        progress.report(STAGE, filled / (double) buffer.capacity());
    }

    /** Reverses the bytes of each {@code width}-byte value of {@code b[0..n)}. */
    static void swapBytes(byte[] b, int n, int width) {
        for (int at = 0; at < n; at += width) {
            for (int lo = at, hi = at + width - 1; lo < hi; lo++, hi--) {
                byte t = b[lo];
                b[lo] = b[hi];
                b[hi] = t;
            }
        }
    }
}
