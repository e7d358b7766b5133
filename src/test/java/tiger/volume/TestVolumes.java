package tiger.volume;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Random;

/** Small volumes for tests, built in memory. */
public final class TestVolumes {
    private TestVolumes() {}

    /**
     * Pseudo-random voxels over the type's whole range, its extremes included (voxel 0 the smallest, voxel 1 the
     * largest), and fractional positive and negative floats; the same for the same arguments.
     */
    public static Volume random(int nx, int ny, int nz, VoxelType type, double slope, double intercept) {
        Volume.Builder builder =
                Volume.builder(nx, ny, nz, type).spacing(0.5, 0.75, 1.25).rescale(slope, intercept);
        ByteBuffer data = builder.allocate();
        Random random = new Random(nx * 31L + ny * 17L + nz + type.ordinal());
        for (int n = 0; n < nx * ny * nz; n++) {
            long value = n == 0 ? lowest(type) : n == 1 ? highest(type) : random.nextInt();
            switch (type) {
                case UINT8:
                case INT8:
                    data.put((byte) value);
                    break;
                case UINT16:
                case INT16:
                    data.putShort((short) value);
                    break;
                case INT32:
                case UINT32:
                    data.putInt((int) value);
                    break;
                case FLOAT32:
                    data.putFloat((float) (random.nextGaussian() * 1000));
                    break;
                case FLOAT64:
                    data.putDouble(random.nextGaussian() * 1e300);
                    break;
                default:
                    throw new AssertionError(type);
            }
        }
        return builder.build();
    }

    /** A volume of the given values, X fastest, with unit spacing. */
    public static Volume of(int nx, int ny, int nz, float... values) {
        Volume.Builder builder = Volume.builder(nx, ny, nz, VoxelType.FLOAT32);
        builder.allocate().asFloatBuffer().put(values);
        return builder.build();
    }

    /** The volume's stored bytes in {@code order}. */
    public static byte[] storedBytes(Volume v, ByteOrder order) {
        ByteBuffer in = v.data(), out = ByteBuffer.allocate(in.capacity()).order(order);
        switch (v.type().bytes()) {
            case 1:
                out.put(in);
                break;
            case 2:
                while (in.hasRemaining()) out.putShort(in.getShort());
                break;
            case 4:
                while (in.hasRemaining()) out.putInt(in.getInt());
                break;
            default:
                while (in.hasRemaining()) out.putLong(in.getLong());
                break;
        }
        return out.array();
    }

    private static int lowest(VoxelType type) {
        switch (type) {
            case INT8:
                return Byte.MIN_VALUE;
            case INT16:
                return Short.MIN_VALUE;
            case INT32:
                return Integer.MIN_VALUE;
            default:
                return 0;
        }
    }

    private static int highest(VoxelType type) {
        switch (type) {
            case UINT8:
                return 0xFF;
            case INT8:
                return Byte.MAX_VALUE;
            case UINT16:
                return 0xFFFF;
            case INT32:
                return Integer.MAX_VALUE;
            case UINT32:
                return -1; // 0xFFFFFFFF as stored
            default:
                return Short.MAX_VALUE;
        }
    }
}
