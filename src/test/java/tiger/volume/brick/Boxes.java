package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.List;
import tiger.volume.Volume;

/** Boxes of voxels for the brick tests: the expected ones cut from a volume in memory, and a source's reads. */
final class Boxes {
    private Boxes() {}

    /** The stored bytes of box {@code origin}, {@code size} of {@code v}, each voxel outside its nearest inside. */
    static byte[] clamped(Volume v, int[] origin, int[] size) {
        int voxel = v.type().bytes();
        ByteBuffer data = v.data();
        byte[] out = new byte[size[0] * size[1] * size[2] * voxel];
        int at = 0;
        for (int z = 0; z < size[2]; z++) {
            for (int y = 0; y < size[1]; y++) {
                for (int x = 0; x < size[0]; x++) {
                    long n = v.index(
                            clamp(origin[0] + x, v.nx()), clamp(origin[1] + y, v.ny()), clamp(origin[2] + z, v.nz()));
                    data.get((int) (n * voxel), out, at, voxel);
                    at += voxel;
                }
            }
        }
        return out;
    }

    /** What {@code source} reads for the box, checking that it advanced the buffer by exactly the box's bytes. */
    static byte[] read(BrickSource source, int level, int[] origin, int[] size) {
        int bytes = size[0] * size[1] * size[2] * source.type().bytes();
        ByteBuffer dst =
                ByteBuffer.allocate(bytes + 3).order(ByteOrder.LITTLE_ENDIAN).position(3);
        source.read(level, origin, size, dst);
        if (dst.position() != bytes + 3)
            throw new AssertionError("advanced to " + dst.position() + ", not " + (bytes + 3));
        byte[] out = new byte[bytes];
        dst.get(3, out);
        return out;
    }

    /** The origins of every brick of a level of {@code layout}. */
    static List<int[]> brickOrigins(BrickLayout layout, int level) {
        List<int[]> origins = new ArrayList<>();
        for (int n = 0; n < layout.brickCount(level); n++) origins.add(layout.origin(layout.key(level, n)));
        return origins;
    }

    private static int clamp(int v, int n) {
        return Math.max(0, Math.min(n - 1, v));
    }
}
