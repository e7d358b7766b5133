package tiger.volume.brick;

import java.nio.ByteBuffer;
import tiger.volume.Volume;
import tiger.volume.VoxelType;
import tiger.volume.zarr.Halving;

/**
 * A {@link Volume} in memory as a {@link BrickSource}: level 0 is the volume, each coarser level the one before
 * halved by {@link Halving}'s 2×2×2 means, down to the first level whose largest side is at most a given size (one
 * brick). Coarser levels are computed on first use, once; reads are safe from several threads.
 */
public final class VolumeBrickSource implements BrickSource {
    private final Volume[] levels;
    private final int[][] dims;
    private final String location;

    /**
     * The levels of {@code volume} down to a largest side of at most {@code coarsestSide}.
     *
     * @param volume level 0
     * @param coarsestSide the largest side the coarsest level may have, at least 1 (e.g. a brick's payload)
     * @param location what the volume was read from, for messages
     */
    public VolumeBrickSource(Volume volume, int coarsestSide, String location) {
        dims = Halving.levelSizes(new int[] {volume.nx(), volume.ny(), volume.nz()}, coarsestSide);
        levels = new Volume[dims.length];
        levels[0] = volume;
        this.location = location;
    }

    /**
     * {@return a level as a volume, halving the one before on first use}
     *
     * @param level the level, 0 the finest
     */
    public synchronized Volume level(int level) {
        if (levels[level] == null) levels[level] = Halving.halve(level(level - 1));
        return levels[level];
    }

    @Override
    public int levelCount() {
        return dims.length;
    }

    @Override
    public int[] dimensions(int level) {
        return dims[level].clone();
    }

    @Override
    public double[] scale(int level) {
        return Halving.levelScale(dims, level);
    }

    @Override
    public VoxelType type() {
        return levels[0].type();
    }

    @Override
    public String location() {
        return location;
    }

    @Override
    public void read(int level, int[] origin, int[] size, ByteBuffer dst) {
        ClampedBox.read(this, level, origin, size, dst, (lo, n, out) -> copyRows(level(level), lo, n, out));
    }

    /** Copies the in-grid box {@code lo}, {@code n} of {@code v}, one row of voxels at a time. */
    private static void copyRows(Volume v, int[] lo, int[] n, ByteBuffer out) {
        int bytes = v.type().bytes(), run = n[0] * bytes, at = out.position();
        ByteBuffer src = v.data();
        for (int z = lo[2]; z < lo[2] + n[2]; z++) {
            for (int y = lo[1]; y < lo[1] + n[1]; y++) {
                out.put(at, src, Math.toIntExact(v.index(lo[0], y, z) * bytes), run);
                at += run;
            }
        }
        out.position(at);
    }
}
