package tiger.volume.brick;

import java.nio.ByteBuffer;
import tiger.volume.StoredRange;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Where the bricks of a volume come from: a pyramid of resolution levels (level 0 the finest), each read one box at
 * a time, so that a volume need never be in memory whole. Implementations are safe to read from several threads at
 * once.
 */
public interface BrickSource {

    /** {@return the number of resolution levels, at least 1} */
    int levelCount();

    /**
     * {@return the grid size of a level, as {@code {nx, ny, nz}}}
     *
     * @param level the level, 0 the finest
     */
    int[] dimensions(int level);

    /**
     * {@return the size of one voxel of a level in voxels of level 0, per axis ({@code {1, 1, 1}} at level 0)}
     *
     * @param level the level, 0 the finest
     */
    double[] scale(int level);

    /** {@return the stored type of every level's voxels} */
    VoxelType type();

    /** {@return what the source reads, for messages: a file, a folder or a URL} */
    String location();

    /**
     * Reads a box of stored values of a level into {@code dst}, x fastest, then y, then z, in little-endian byte
     * order, {@code type().bytes()} bytes a voxel. Coordinates outside the level's grid read the nearest voxel of the
     * grid (clamp to edge, as the rendering contract's reconstruction does), so a brick's apron at a volume face
     * holds what the GPU's clamp would have read.
     *
     * @param level the level, 0 the finest
     * @param origin the box's first voxel {@code {x, y, z}}, possibly outside the grid
     * @param size the box's size {@code {sx, sy, sz}}, each at least 1
     * @param dst where the values go, from its position, which it advances by the box's byte count
     * @throws VolumeException when the source cannot be read, naming it and what is wrong
     */
    void read(int level, int[] origin, int[] size, ByteBuffer dst) throws VolumeException;

    /**
     * Reads a whole level for the range of its stored values, in slabs of at most {@link
     * HalvedLevels#MAX_BLOCK_BYTES} (but always one slice). Of the coarsest level it is an estimate of level 0's, for
     * a store whose metadata states none: a level of means is narrower than the data, so say it is one.
     *
     * @param level the level, 0 the finest
     * @return the range of the level's stored values
     * @throws VolumeException when the source cannot be read or holds a NaN or infinite value, naming it and what is
     *     wrong
     */
    default StoredRange storedRange(int level) throws VolumeException {
        int[] n = dimensions(level);
        long slice = (long) n[0] * n[1];
        int slab = (int) Math.max(1, Math.min(n[2], HalvedLevels.MAX_BLOCK_BYTES / (slice * type().bytes())));
        if (slab * slice * type().bytes() > Integer.MAX_VALUE) {
            throw new VolumeException(
                    location(), "a slice of level " + level + " is more than 2 GiB to read at once", null);
        }
        ByteBuffer buffer = ByteBuffer.allocate((int) (slab * slice * type().bytes()));
        StoredRange range = StoredRange.empty();
        for (int z = 0; z < n[2]; z += slab) {
            int depth = Math.min(slab, n[2] - z);
            buffer.clear();
            read(level, new int[] {0, 0, z}, new int[] {n[0], n[1], depth}, buffer);
            try {
                range = range.merge(StoredRange.scan(buffer, type(), 0, slice * depth));
            } catch (IllegalArgumentException e) { // a NaN or infinite voxel
                throw new VolumeException(location(), "level " + level + " from slice " + z + ": " + e.getMessage(), e);
            }
        }
        return range;
    }
}
