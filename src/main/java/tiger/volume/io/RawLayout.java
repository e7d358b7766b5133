package tiger.volume.io;

import java.nio.ByteOrder;
import java.util.Objects;
import tiger.volume.VoxelType;

/**
 * What a headerless file cannot say about itself: dims, voxel type, byte order and spacing. {@code nz = 0} asks
 * for the slice count to be taken from the data: the slice range of a series, or the size of a single raw file.
 */
public record RawLayout(int nx, int ny, int nz, VoxelType type, ByteOrder order, double sx, double sy, double sz) {
    /**
     * Checks the layout: positive dims ({@code nz} may be 0), a type and byte order, positive finite spacing.
     * @param nx the size along x
     * @param ny the size along y
     * @param nz the size along z, or 0 to take it from the data
     * @param type the stored voxel type
     * @param order the byte order of multi-byte voxels
     * @param sx spacing along x
     * @param sy spacing along y
     * @param sz spacing along z
     */
    public RawLayout {
        if (nx <= 0 || ny <= 0 || nz < 0) {
            throw new IllegalArgumentException(
                    "raw dims must be positive (nz may be 0), got " + nx + "x" + ny + "x" + nz);
        }
        Objects.requireNonNull(type);
        Objects.requireNonNull(order);
        for (double s : new double[] {sx, sy, sz}) {
            if (!(s > 0) || Double.isInfinite(s)) {
                throw new IllegalArgumentException(
                        "raw spacing must be positive and finite, got " + sx + "x" + sy + "x" + sz);
            }
        }
    }
}
