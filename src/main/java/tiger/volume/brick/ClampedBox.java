package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Arrays;

/**
 * The clamp-to-edge half of {@link BrickSource#read}, shared by the sources: checks the call, reads the part of the
 * box inside the level's grid through the source's own {@link InGrid} reader, and repeats the edge voxels into the
 * part outside. A box wholly inside the grid is read straight into the destination.
 */
final class ClampedBox {
    private ClampedBox() {}

    /** Reads a box that lies inside a level's grid. */
    interface InGrid {
        /**
         * Reads voxels {@code lo} to {@code lo + size − 1}, all inside the grid, x fastest, little-endian, from
         * {@code dst}'s position, which it advances by the box's bytes.
         */
        void read(int[] lo, int[] size, ByteBuffer dst);
    }

    /** Checks the arguments of {@link BrickSource#read} on {@code source}, then reads the box through {@code inGrid}. */
    static void read(BrickSource source, int level, int[] origin, int[] size, ByteBuffer dst, InGrid inGrid) {
        if (level < 0 || level >= source.levelCount()) {
            throw new IndexOutOfBoundsException(
                    "level " + level + " of " + source.location() + ", which has " + source.levelCount());
        }
        if (origin.length != 3 || size.length != 3 || size[0] < 1 || size[1] < 1 || size[2] < 1) {
            throw new IllegalArgumentException("a box needs 3 coordinates and sizes of at least 1, got "
                    + Arrays.toString(origin) + " " + Arrays.toString(size));
        }
        int voxel = source.type().bytes();
        long bytes = (long) size[0] * size[1] * size[2] * voxel;
        if (bytes > dst.remaining()) {
            throw new IllegalArgumentException("a box of " + bytes + " bytes, " + dst.remaining() + " left in dst");
        }
        int[] dims = source.dimensions(level);
        int[] lo = new int[3], in = new int[3];
        boolean inside = true;
        for (int a = 0; a < 3; a++) {
            lo[a] = clamp(origin[a], dims[a]);
            in[a] = clamp(origin[a] + (long) size[a] - 1, dims[a]) - lo[a] + 1;
            inside &= lo[a] == origin[a] && in[a] == size[a];
        }
        ByteBuffer out =
                dst.order() == ByteOrder.LITTLE_ENDIAN ? dst : dst.duplicate().order(ByteOrder.LITTLE_ENDIAN);
        if (inside) {
            inGrid.read(lo, in, out);
        } else {
            ByteBuffer dense =
                    ByteBuffer.allocate(in[0] * in[1] * in[2] * voxel).order(ByteOrder.LITTLE_ENDIAN);
            inGrid.read(lo, in, dense);
            repeatEdges(dense, lo, in, origin, size, dims, voxel, out);
        }
        if (out != dst) dst.position(out.position());
    }

    /** Copies {@code dense} (the in-grid part) into the whole box, each voxel outside the grid its nearest inside. */
    private static void repeatEdges(
            ByteBuffer dense, int[] lo, int[] in, int[] origin, int[] size, int[] dims, int voxel, ByteBuffer out) {
        int at = out.position();
        for (int z = 0; z < size[2]; z++) {
            int dz = clamp(origin[2] + (long) z, dims[2]) - lo[2];
            for (int y = 0; y < size[1]; y++) {
                int row = ((dz * in[1]) + clamp(origin[1] + (long) y, dims[1]) - lo[1]) * in[0];
                for (int x = 0; x < size[0]; x++) {
                    int dx = clamp(origin[0] + (long) x, dims[0]) - lo[0];
                    out.put(at, dense, (row + dx) * voxel, voxel);
                    at += voxel;
                }
            }
        }
        out.position(at);
    }

    private static int clamp(long v, int n) {
        return (int) Math.max(0, Math.min(n - 1, v));
    }
}
