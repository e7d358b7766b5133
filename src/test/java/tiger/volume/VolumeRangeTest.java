package tiger.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.ByteBuffer;
import java.util.Random;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** The range {@link Volume.Builder#build} scans for, against a plain loop over {@link Volume#value}. */
class VolumeRangeTest {
    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void theScannedRangeIsEveryVoxelsExtremes(VoxelType type) {
        // more voxels than the scan's chunks and parallel runs, with the extremes in the last voxel of a chunk and
        // in the very last voxel, and values that are negative as signed and large as unsigned
        int nx = 100, ny = 70, nz = 13;
        Volume.Builder b = Volume.builder(nx, ny, nz, type).rescale(-2, 7);
        ByteBuffer d = b.allocate();
        Random random = new Random(type.ordinal());
        int voxels = nx * ny * nz;
        for (int i = 0; i < voxels; i++) {
            int bits = random.nextInt(1 << 6) + 20; // middling values...
            if (i == (1 << 14) - 1) bits = -1; // ...all ones: 255 / 65535 unsigned, -1 signed, NaN-free float
            if (i == voxels - 1) bits = 0x80; // ...the sign bit of an 8-bit type
            switch (type) {
                case UINT8:
                case INT8:
                    d.put((byte) bits);
                    break;
                case UINT16:
                case INT16:
                    d.putShort((short) (i == voxels - 1 ? 0x8000 : bits));
                    break;
                case INT32:
                case UINT32:
                    d.putInt(i == voxels - 1 ? 0x80000000 : bits);
                    break;
                case FLOAT64:
                    d.putDouble(i == voxels - 1 ? -1e300 : bits);
                    break;
                default:
                    d.putFloat(i == voxels - 1 ? -1e6f : bits);
            }
        }
        Volume v = b.build();
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    lo = Math.min(lo, v.value(i, j, k));
                    hi = Math.max(hi, v.value(i, j, k));
                }
            }
        }
        assertEquals(lo, v.min(), 0, type + " minimum");
        assertEquals(hi, v.max(), 0, type + " maximum");
    }
}
