package tiger.volume.zarr;

import java.nio.ByteBuffer;
import tiger.volume.VoxelType;

/** Stores one voxel's value in a little-endian buffer, by type. */
final class Voxels {
    private Voxels() {}

    /** Puts {@code value}, already rounded for an integer type, at byte {@code at} of {@code b}. */
    static void put(ByteBuffer b, int at, VoxelType type, double value) {
        switch (type) {
            case UINT8:
            case INT8:
                b.put(at, (byte) (long) value);
                break;
            case UINT16:
            case INT16:
                b.putShort(at, (short) (long) value);
                break;
            case UINT32:
            case INT32:
                b.putInt(at, (int) (long) value);
                break;
            case FLOAT32:
                b.putFloat(at, (float) value);
                break;
            case FLOAT64:
                b.putDouble(at, value);
                break;
            default:
                throw new AssertionError(type);
        }
    }
}
