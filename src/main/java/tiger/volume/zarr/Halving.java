package tiger.volume.zarr;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * The next coarser level of a pyramid: each voxel the mean of a 2×2×2 block of the finer level (1 along an axis of
 * size 1), blocks at odd far edges averaging the voxels they hold; integer means round half up, so the level keeps
 * the type. Its voxel size is twice the finer one's along each halved axis. The one rule of every pyramid Tiger
 * makes: {@code ./tiger convert}, the large-store generator and the levels a brick source derives on demand.
 */
public final class Halving {
    private Halving() {}

    /** The stored values of a finer level, by voxel position. */
    public interface Grid {
        /**
         * {@return the stored value of voxel (x, y, z)}
         *
         * @param x the voxel's index along x
         * @param y along y
         * @param z along z
         */
        double stored(int x, int y, int z);
    }

    /**
     * {@return the size of the halved axis of size {@code n}}
     *
     * @param n the finer level's size along the axis
     */
    public static int halved(int n) {
        return n == 1 ? 1 : (n + 1) / 2;
    }

    /**
     * {@return the sizes of a pyramid's levels: {@code finest}, then its halvings until the largest side is at most
     * {@code coarsestSide}}
     *
     * @param finest level 0's size {@code {nx, ny, nz}}
     * @param coarsestSide the largest side the coarsest level may have, at least 1
     */
    public static int[][] levelSizes(int[] finest, int coarsestSide) {
        if (coarsestSide < 1) throw new IllegalArgumentException("coarsest side must be at least 1: " + coarsestSide);
        List<int[]> sizes = new ArrayList<>();
        for (int[] n = finest.clone(); ; n = new int[] {halved(n[0]), halved(n[1]), halved(n[2])}) {
            sizes.add(n);
            if (Math.max(n[0], Math.max(n[1], n[2])) <= coarsestSide) return sizes.toArray(new int[0][]);
        }
    }

    /**
     * {@return the size of a voxel of {@code sizes[level]} in voxels of {@code sizes[0]}, per axis: doubled along each
     * axis halved on the way there}
     *
     * @param sizes the grid sizes of a pyramid's levels, as {@link #levelSizes} gives them
     * @param level the level, 0 the finest
     */
    public static double[] levelScale(int[][] sizes, int level) {
        double[] s = {1, 1, 1};
        for (int l = 1; l <= level; l++) {
            for (int a = 0; a < 3; a++) s[a] *= factor(sizes[l - 1][a]);
        }
        return s;
    }

    /**
     * {@return {@code v} halved, its spacing doubled along each halved axis}
     *
     * @param v the finer level
     */
    public static Volume halve(Volume v) {
        int[] finer = {v.nx(), v.ny(), v.nz()};
        int nx = halved(v.nx()), ny = halved(v.ny()), nz = halved(v.nz());
        Volume.Builder b = Volume.builder(nx, ny, nz, v.type())
                .spacing(v.sx() * factor(v.nx()), v.sy() * factor(v.ny()), v.sz() * factor(v.nz()))
                .rescale(v.slope(), v.intercept());
        ByteBuffer out = b.allocate();
        Grid grid = (x, y, z) -> v.stored(v.index(x, y, z));
        long slice = (long) nx * ny * v.type().bytes();
        IntStream.range(0, nz)
                .parallel()
                .forEach(k -> halve(
                        grid,
                        finer,
                        new int[] {0, 0, k},
                        new int[] {nx, ny, 1},
                        v.type(),
                        out.duplicate().order(ByteOrder.LITTLE_ENDIAN).position((int) (k * slice))));
        return b.build();
    }

    /**
     * Writes a box of the halved level: voxels {@code lo} to {@code lo + size − 1} of the coarser grid, each the
     * mean of its block of {@code finer}, x fastest, then y, then z, little-endian, from {@code dst}'s position,
     * which it advances.
     *
     * @param finer the finer level's stored values; only the blocks of the box are read
     * @param finerDims the finer level's size {@code {nx, ny, nz}}
     * @param lo the box's first voxel in the coarser grid, inside it
     * @param size the box's size, inside the coarser grid
     * @param type the voxel type of both levels
     * @param dst where the voxels go, little-endian
     */
    public static void halve(Grid finer, int[] finerDims, int[] lo, int[] size, VoxelType type, ByteBuffer dst) {
        int fx = factor(finerDims[0]), fy = factor(finerDims[1]), fz = factor(finerDims[2]);
        int at = dst.position();
        for (int k = lo[2]; k < lo[2] + size[2]; k++) {
            for (int j = lo[1]; j < lo[1] + size[1]; j++) {
                for (int i = lo[0]; i < lo[0] + size[0]; i++) {
                    double sum = 0;
                    int count = 0;
                    for (int z = k * fz; z < Math.min(finerDims[2], k * fz + fz); z++) {
                        for (int y = j * fy; y < Math.min(finerDims[1], j * fy + fy); y++) {
                            for (int x = i * fx; x < Math.min(finerDims[0], i * fx + fx); x++) {
                                sum += finer.stored(x, y, z);
                                count++;
                            }
                        }
                    }
                    double mean = sum / count;
                    Voxels.put(dst, at, type, type.isInteger() ? Math.floor(mean + 0.5) : mean);
                    at += type.bytes();
                }
            }
        }
        dst.position(at);
    }

    /** {@return how many finer voxels a coarser one spans along an axis of size {@code n}: 1 or 2} */
    private static int factor(int n) {
        return n == 1 ? 1 : 2;
    }
}
