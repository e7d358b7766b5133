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
        if (coarsestSide < 1) throw new IllegalArgumentException("coarsest side must be at least 1: " + coarsestSide);
        int[] n = {volume.nx(), volume.ny(), volume.nz()};
        java.util.List<int[]> sizes = new java.util.ArrayList<>();
        sizes.add(n);
        while (Math.max(n[0], Math.max(n[1], n[2])) > coarsestSide) {
            n = new int[] {Halving.halved(n[0]), Halving.halved(n[1]), Halving.halved(n[2])};
            sizes.add(n);
        }
        dims = sizes.toArray(new int[0][]);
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
        double[] s = {1, 1, 1};
        for (int l = 1; l <= level; l++) {
            for (int a = 0; a < 3; a++) {
                if (dims[l - 1][a] > 1) s[a] *= 2;
            }
        }
        return s;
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
        Volume v = level(level);
        int bytes = v.type().bytes();
        ByteBuffer src = v.data();
        int nx = v.nx();
        // the run of the box's x inside the grid, copied whole; the voxels left and right of it repeat the edge
        int x0 = clamp(origin[0], nx), x1 = clamp(origin[0] + size[0] - 1, nx);
        int before = Math.max(0, Math.min(size[0], -origin[0]));
        int inside = origin[0] + size[0] <= 0 || origin[0] >= nx ? 0 : x1 - x0 + 1;
        int after = size[0] - before - inside;
        byte[] run = new byte[inside * bytes];
        byte[] edge = new byte[bytes];
        for (int z = 0; z < size[2]; z++) {
            int k = clamp(origin[2] + z, v.nz());
            for (int y = 0; y < size[1]; y++) {
                int j = clamp(origin[1] + y, v.ny());
                int row = Math.toIntExact(v.index(0, j, k) * bytes);
                src.get(row + x0 * bytes, edge);
                for (int i = 0; i < before; i++) dst.put(edge);
                src.get(row + x0 * bytes, run);
                dst.put(run);
                src.get(row + x1 * bytes, edge);
                for (int i = 0; i < after; i++) dst.put(edge);
            }
        }
    }

    private static int clamp(int i, int n) {
        return Math.max(0, Math.min(n - 1, i));
    }
}
