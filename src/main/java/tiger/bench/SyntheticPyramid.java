package tiger.bench;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.atomic.AtomicLong;
import java.util.stream.IntStream;
import tiger.volume.ValueRange;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.brick.BrickSource;
import tiger.volume.brick.HalvedLevels;
import tiger.volume.brick.OmeZarrBrickSource;
import tiger.volume.zarr.LocalStore;
import tiger.volume.zarr.OmeZarrWriter;

/**
 * The synthetic large volume of the streaming benchmark, written as an OME-Zarr pyramid chunk by chunk, so that a
 * 4096×4096×2048 uint16 volume (64 GiB of voxels) needs a few chunks of memory per thread, never the volume.
 *
 * <p>It looks like a cleared tissue sample under a light-sheet microscope: an ellipsoid of tissue spanning 90 % of
 * each axis (zero outside, so the chunks beyond it hold only the fill value and are left out, as Zarr v2 allows),
 * its background varying slowly, holding cells on a jittered 40-voxel lattice (three in four places), each a
 * bright membrane around a dimmer cytoplasm and a bright nucleus, with 5 bits of noise over the tissue. Level 0 is
 * {@link #value}; each further level is the halving of the one before ({@link HalvedLevels#readHalved}, the rule of
 * {@code ./tiger convert}), read back from the chunks just written, down to a largest side of 64. The metadata states
 * the values' range ({@link #VALUE_RANGE}) as omero's window.
 */
public final class SyntheticPyramid {
    /** The size of the benchmark's volume. */
    public static final int[] FULL_SIZE = {4096, 4096, 2048};

    /**
     * The stored values' range, known from {@link #value}: 0 outside the tissue, at most a nucleus's 2600 + 255 with
     * 31 of noise. Written as the store's omero window, so a streamed render needs no range.
     */
    public static final ValueRange VALUE_RANGE = new ValueRange(0, 2600 + 255 + 31);

    private static final int CELL = 40;

    private SyntheticPyramid() {}

    /**
     * What was written.
     *
     * @param levels the levels, finest first
     * @param chunksWritten the chunks written, all levels
     * @param chunksOmitted the chunks left out because they hold only zeros
     * @param storedBytes the bytes of the chunks written, compressed
     * @param voxels the voxels of all levels
     * @param levelSeconds the time each level took, finest first
     * @param seconds the time taken in all
     */
    public record Report(
            List<OmeZarrWriter.Level> levels,
            long chunksWritten,
            long chunksOmitted,
            long storedBytes,
            long voxels,
            List<Double> levelSeconds,
            double seconds) {}

    /**
     * {@return the stored value of level-0 voxel (x, y, z) of a volume of {@code n}: 0 outside the tissue, up to
     * 2886}
     *
     * @param x the voxel's index along x
     * @param y along y
     * @param z along z
     * @param n the volume's size {@code {nx, ny, nz}}
     */
    public static int value(int x, int y, int z, int[] n) {
        return value(x, y, z, n, waveX(x), waveYZ(y, z));
    }

    /** The background's variation along x (StrictMath, so every machine writes the same store). */
    private static double waveX(int x) {
        return 120 * StrictMath.sin(x * 0.0086);
    }

    /** Its variation over y and z. */
    private static double waveYZ(int y, int z) {
        return 90 * StrictMath.sin(y * 0.0113 + z * 0.0071);
    }

    /** {@link #value} given the background's two waves at the voxel, which a chunk computes once per column and row. */
    private static int value(int x, int y, int z, int[] n, double waveX, double waveYZ) {
        double u = 2 * (x + 0.5) / n[0] - 1, v = 2 * (y + 0.5) / n[1] - 1, w = 2 * (z + 0.5) / n[2] - 1;
        if (u * u + v * v + w * w > 0.81) return 0;
        int noise = mix(x, y, mix(z, 7, 11)) & 31;
        int tissue = 500 + (int) (waveX + waveYZ);
        int ix = x / CELL, iy = y / CELL, iz = z / CELL, h = mix(ix, iy, iz);
        if ((h & 3) == 0) return tissue + noise;
        int r = 5 + (h >>> 12) % 7; // centres 15..24 into the cell and r + 2 <= 13: a cell stays in its place
        int dx = x - (ix * CELL + 15 + (h >>> 2) % 10),
                dy = y - (iy * CELL + 15 + (h >>> 6) % 10),
                dz = z - (iz * CELL + 15 + (h >>> 9) % 10);
        int d2 = dx * dx + dy * dy + dz * dz;
        if (d2 * 4 <= r * r) return 2600 + ((h >>> 16) & 255) + noise; // nucleus
        if (d2 <= r * r) return 1400 + noise; // cytoplasm
        if (d2 <= (r + 2) * (r + 2)) return 2000 + noise; // membrane
        return tissue + noise;
    }

    /**
     * Writes the pyramid of a volume of {@code size} into the folder {@code out}, which must not exist yet.
     *
     * @param out the store folder to create
     * @param size the volume's size {@code {nx, ny, nz}}, each at least 1
     * @param threads the threads that compute and compress chunks, at least 1
     * @return what was written
     * @throws VolumeException when {@code out} exists or cannot be written
     */
    public static Report write(Path out, int[] size, int threads) throws VolumeException {
        long start = System.nanoTime();
        List<OmeZarrWriter.Level> levels =
                OmeZarrWriter.levels(new OmeZarrWriter.Level(size[0], size[1], size[2], 1, 1, 1));
        OmeZarrWriter.writeMetadata(out, levels, VoxelType.UINT16, 1, 0, VALUE_RANGE);
        BrickSource written = OmeZarrBrickSource.open(new LocalStore(out));
        AtomicLong chunks = new AtomicLong(), omitted = new AtomicLong(), stored = new AtomicLong();
        long voxels = 0;
        List<Double> levelSeconds = new ArrayList<>();
        boolean[] finer = null;
        ForkJoinPool pool = new ForkJoinPool(threads);
        try {
            for (int l = 0; l < levels.size(); l++) {
                long levelStart = System.nanoTime();
                OmeZarrWriter.Level level = levels.get(l);
                voxels += (long) level.nx() * level.ny() * level.nz();
                int[] c = level.chunk(), grid = grid(level);
                boolean[] present = new boolean[grid[0] * grid[1] * grid[2]];
                int at = l;
                boolean[] below = finer;
                pool.submit(() -> IntStream.range(0, present.length).parallel().forEach(k -> {
                            int kx = k % grid[0], ky = k / grid[0] % grid[1], kz = k / grid[0] / grid[1];
                            int[] lo = {kx * c[0], ky * c[1], kz * c[2]};
                            int[] in = {
                                Math.min(c[0], level.nx() - lo[0]),
                                Math.min(c[1], level.ny() - lo[1]),
                                Math.min(c[2], level.nz() - lo[2])
                            };
                            boolean empty =
                                    at == 0 ? outsideTissue(lo, in, size) : allAbsent(below, levels, at, lo, in);
                            long bytes = 0;
                            if (!empty) {
                                byte[] chunk = at == 0 ? levelZero(lo, c, in, size) : halved(written, at, lo, c, in);
                                bytes = OmeZarrWriter.writeChunk(out, at, kz, ky, kx, chunk);
                            }
                            present[k] = bytes > 0;
                            (bytes > 0 ? chunks : omitted).incrementAndGet();
                            stored.addAndGet(bytes);
                        }))
                        .get();
                finer = present;
                levelSeconds.add((System.nanoTime() - levelStart) / 1e9);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new VolumeException(out, "interrupted", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof VolumeException) throw (VolumeException) e.getCause();
            throw new VolumeException(out, "cannot write: " + e.getCause(), e.getCause());
        } finally {
            pool.shutdown();
        }
        return new Report(
                levels,
                chunks.get(),
                omitted.get(),
                stored.get(),
                voxels,
                levelSeconds,
                (System.nanoTime() - start) / 1e9);
    }

    /** The number of chunks of a level along x, y, z. */
    private static int[] grid(OmeZarrWriter.Level level) {
        int[] c = level.chunk();
        return new int[] {(level.nx() + c[0] - 1) / c[0], (level.ny() + c[1] - 1) / c[1], (level.nz() + c[2] - 1) / c[2]
        };
    }

    /** A chunk of level 0, whole (zero padding at the far edges), little-endian. */
    private static byte[] levelZero(int[] lo, int[] c, int[] in, int[] size) {
        ByteBuffer chunk = ByteBuffer.allocate(c[0] * c[1] * c[2] * 2).order(ByteOrder.LITTLE_ENDIAN);
        double[] waveX = new double[in[0]];
        for (int x = 0; x < in[0]; x++) waveX[x] = waveX(lo[0] + x);
        for (int z = 0; z < in[2]; z++) {
            for (int y = 0; y < in[1]; y++) {
                int at = ((z * c[1] + y) * c[0]) * 2;
                double waveYZ = waveYZ(lo[1] + y, lo[2] + z);
                for (int x = 0; x < in[0]; x++) {
                    chunk.putShort(at + 2 * x, (short) value(lo[0] + x, lo[1] + y, lo[2] + z, size, waveX[x], waveYZ));
                }
            }
        }
        return chunk.array();
    }

    /** A chunk of {@code level}: the halving of the level below, read back from its chunks, placed in a whole chunk. */
    private static byte[] halved(BrickSource written, int level, int[] lo, int[] c, int[] in) {
        ByteBuffer box = ByteBuffer.allocate(in[0] * in[1] * in[2] * 2).order(ByteOrder.LITTLE_ENDIAN);
        HalvedLevels.readHalved(written, level - 1, lo, in, box);
        if (in[0] == c[0] && in[1] == c[1] && in[2] == c[2]) return box.array();
        byte[] chunk = new byte[c[0] * c[1] * c[2] * 2];
        for (int z = 0; z < in[2]; z++) {
            for (int y = 0; y < in[1]; y++) {
                System.arraycopy(
                        box.array(), ((z * in[1] + y) * in[0]) * 2, chunk, ((z * c[1] + y) * c[0]) * 2, in[0] * 2);
            }
        }
        return chunk;
    }

    /** Whether the box lies wholly outside the tissue ellipsoid: its point nearest the centre does. */
    private static boolean outsideTissue(int[] lo, int[] in, int[] size) {
        double d2 = 0;
        for (int a = 0; a < 3; a++) {
            double first = 2 * (lo[a] + 0.5) / size[a] - 1, last = 2 * (lo[a] + in[a] - 0.5) / size[a] - 1;
            double nearest = first > 0 ? first : last < 0 ? last : 0;
            d2 += nearest * nearest;
        }
        return d2 > 0.81;
    }

    /** Whether every chunk of the finer level beneath the box was left out, so the halving is all zero too. */
    private static boolean allAbsent(boolean[] finer, List<OmeZarrWriter.Level> levels, int level, int[] lo, int[] in) {
        OmeZarrWriter.Level below = levels.get(level - 1);
        int[] n = {below.nx(), below.ny(), below.nz()}, c = below.chunk(), grid = grid(below);
        int[] first = new int[3], last = new int[3];
        for (int a = 0; a < 3; a++) {
            int f = n[a] == 1 ? 1 : 2;
            first[a] = lo[a] * f / c[a];
            last[a] = (Math.min(n[a], (lo[a] + in[a]) * f) - 1) / c[a];
        }
        for (int z = first[2]; z <= last[2]; z++) {
            for (int y = first[1]; y <= last[1]; y++) {
                for (int x = first[0]; x <= last[0]; x++) {
                    if (finer[(z * grid[1] + y) * grid[0] + x]) return false;
                }
            }
        }
        return true;
    }

    /** A 32-bit hash of three integers (murmur3's finalizer over a linear mix). */
    private static int mix(int a, int b, int c) {
        int h = a * 0x9E3779B1 + b * 0x85EBCA77 + c * 0xC2B2AE3D;
        h ^= h >>> 16;
        h *= 0x85EBCA6B;
        h ^= h >>> 13;
        h *= 0xC2B2AE35;
        return h ^ (h >>> 16);
    }
}
