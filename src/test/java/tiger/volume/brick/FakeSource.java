package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import tiger.volume.VoxelType;

/**
 * A one-level uint16 source for the cache tests, whose voxel (x, y, z) holds {@code x + 5y + 11z} (clamped to the
 * grid), and which runs a hook before each read: to sleep, block or fail. It logs the origin of every read.
 */
final class FakeSource implements BrickSource {
    /** Runs before a read of the box at {@code origin}. */
    interface Hook {
        void before(int[] origin) throws InterruptedException;
    }

    final List<int[]> reads = new CopyOnWriteArrayList<>();
    private final int[] dims;
    private final Hook hook;

    FakeSource(int[] dims, Hook hook) {
        this.dims = dims;
        this.hook = hook;
    }

    static int value(int x, int y, int z) {
        return x + 5 * y + 11 * z;
    }

    @Override
    public int levelCount() {
        return 1;
    }

    @Override
    public int[] dimensions(int level) {
        return dims.clone();
    }

    @Override
    public double[] scale(int level) {
        return new double[] {1, 1, 1};
    }

    @Override
    public VoxelType type() {
        return VoxelType.UINT16;
    }

    @Override
    public String location() {
        return "fake";
    }

    @Override
    public void read(int level, int[] origin, int[] size, ByteBuffer dst) {
        reads.add(origin.clone());
        try {
            hook.before(origin);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new tiger.volume.VolumeException("fake", "interrupted", e);
        }
        for (int z = 0; z < size[2]; z++) {
            for (int y = 0; y < size[1]; y++) {
                for (int x = 0; x < size[0]; x++) {
                    dst.putShort((short) value(
                            clamp(origin[0] + x, dims[0]),
                            clamp(origin[1] + y, dims[1]),
                            clamp(origin[2] + z, dims[2])));
                }
            }
        }
    }

    private static int clamp(int v, int n) {
        return Math.max(0, Math.min(n - 1, v));
    }
}
