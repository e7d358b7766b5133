package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * Where a header says a volume's voxels are and how they are stored: the grid, the byte order, the files that
 * each hold an equal share in order, and the rescale to physical values. Reading it is the same for every format
 * whose voxels are plain or deflated bytes, so the readers of those formats only parse headers into one of these.
 */
final class VoxelSource {
    private final Path file;
    private final VoxelGrid grid;
    private final ByteOrder order;
    private final List<DataPart> parts;
    private final double slope, intercept;
    private final boolean exact;
    /** The sample bits DICOM data hold, corrected in each part once read; null for the other formats. */
    private final StoredBits bits;

    private VoxelSource(
            Path file,
            VoxelGrid grid,
            ByteOrder order,
            List<DataPart> parts,
            double slope,
            double intercept,
            boolean exact,
            StoredBits bits) {
        this.file = file;
        this.grid = grid;
        this.order = order;
        this.parts = List.copyOf(parts);
        this.slope = slope;
        this.intercept = intercept;
        this.exact = exact;
        this.bits = bits;
    }

    /**
     * @param file  the file messages about the volume name (the header, the folder, the slice pattern)
     * @param exact whether each part must end where its share ends: for headerless data, whose size is all that
     *              can tell wrong dims; a header format may leave other data after the voxels
     * @throws VolumeException if the parts cannot split the voxels evenly
     */
    static VoxelSource of(
            Path file,
            VoxelGrid grid,
            ByteOrder order,
            List<DataPart> parts,
            double slope,
            double intercept,
            boolean exact)
            throws VolumeException {
        if (parts.isEmpty()
                || grid.byteCount() % parts.size() != 0
                || grid.byteCount() / parts.size() % grid.type().bytes() != 0) {
            throw new VolumeException(file, parts.size() + " data files cannot hold equal shares of " + grid);
        }
        return new VoxelSource(file, grid, order, parts, slope, intercept, exact, null);
    }

    /** This source with each part's samples corrected to their stored bits after reading. */
    VoxelSource withStoredBits(StoredBits stored) {
        return new VoxelSource(file, grid, order, parts, slope, intercept, exact, stored.needed() ? stored : null);
    }

    /** A volume in one headerless share: no rescale, nothing after the voxels. */
    static VoxelSource headerless(Path file, VoxelGrid grid, ByteOrder order, List<DataPart> parts)
            throws VolumeException {
        return of(file, grid, order, parts, 1, 0, true);
    }

    /**
     * Checks every part against its file's size, then allocates the volume and reads the parts into it: several
     * parts on a few threads at once, each into its own region, since decoding gzip slices is CPU-bound.
     * @throws VolumeException naming the file at fault (the first in file order when several fail)
     */
    Volume read(ReadOptions options) throws VolumeException {
        long share = grid.byteCount() / parts.size();
        for (DataPart part : parts) checkSize(part, share);
        VoxelSink sink = VoxelSink.allocate(file, grid, options);
        int threads = Math.min(parts.size(), Runtime.getRuntime().availableProcessors());
        if (threads == 1) {
            for (int p = 0; p < parts.size(); p++) readPart(sink, p, share);
        } else {
            readConcurrently(sink, share, threads);
        }
        return sink.build(slope, intercept);
    }

    private void readConcurrently(VoxelSink sink, long share, int threads) throws VolumeException {
        ExecutorService pool = Executors.newFixedThreadPool(threads, task -> {
            Thread thread = new Thread(task, "volume read of " + file.getFileName());
            thread.setDaemon(true);
            return thread;
        });
        try {
            List<Future<?>> reads = new ArrayList<>(parts.size());
            for (int p = 0; p < parts.size(); p++) {
                int part = p;
                reads.add(pool.submit(() -> {
                    readPart(sink, part, share);
                    return null;
                }));
            }
            for (Future<?> read : reads) await(read);
        } finally {
            pool.shutdownNow();
            awaitTermination(pool);
        }
    }

    /**
     * Waits for the reading threads to end, so that none of them, nor a slice file it has open, outlives a read
     * that failed or was cancelled; each stops at its next cancellation check. A minute bounds the wait.
     */
    private static void awaitTermination(ExecutorService pool) {
        boolean interrupted = false;
        long deadline = System.nanoTime() + TimeUnit.MINUTES.toNanos(1);
        while (!pool.isTerminated() && System.nanoTime() < deadline) {
            try {
                pool.awaitTermination(100, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                interrupted = true;
            }
        }
        if (interrupted) Thread.currentThread().interrupt();
    }

    /** Waits for one part, rethrowing its failure as it was thrown. */
    private static void await(Future<?> read) throws VolumeException {
        try {
            read.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new CancellationException("interrupted");
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof VolumeException) throw (VolumeException) cause;
            if (cause instanceof RuntimeException) throw (RuntimeException) cause;
            if (cause instanceof Error) throw (Error) cause;
            throw new IllegalStateException(cause);
        }
    }

    /**
     * Reads part {@code p} into its region and scans that for its range while it is in cache. Plain bytes in the
     * volume's byte order go straight from the file into the volume ({@link #checkSize} has bounded their size).
     */
    private void readPart(VoxelSink sink, int p, long share) throws VolumeException {
        DataPart part = parts.get(p);
        if (part.compression() == Compression.NONE
                && (order == ByteOrder.LITTLE_ENDIAN || grid.type().bytes() == 1)) {
            sink.readAt(p * share, part.file(), part.offset() + part.skip(), share);
        } else {
            try (InputStream in = part.open()) {
                sink.readAt(p * share, in, share, order, part.file());
                if (exact && in.read() != -1) throw tooLong(part, share);
            } catch (IOException e) {
                throw VolumeFiles.failure(part.file(), e);
            }
        }
        if (bits != null) bits.apply(sink.region(p * share, share));
        sink.scan(p * share, share);
    }

    private void checkSize(DataPart part, long share) throws VolumeException {
        long available = part.maxVoxelBytes();
        boolean plain = part.compression() == Compression.NONE;
        if (available < share) {
            throw new VolumeException(
                    part.file(),
                    (plain ? "holds " : "decodes to at most ") + available + " bytes of voxels, less than "
                            + describeShare(share) + " (truncated, or the header's dims are wrong)");
        }
        if (exact && plain && available > share) throw tooLong(part, share);
    }

    private VolumeException tooLong(DataPart part, long share) {
        return new VolumeException(
                part.file(), "holds more than " + describeShare(share) + " (are the dims or the voxel type wrong?)");
    }

    /** For messages: the bytes one part should hold. */
    private String describeShare(long share) {
        return parts.size() == 1
                ? "the " + share + " bytes of " + grid
                : "the " + share + " bytes per file that " + parts.size() + " files of " + grid + " need";
    }
}
