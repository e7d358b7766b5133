package tiger.volume.brick;

import java.nio.ByteBuffer;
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
}
