package tiger.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.ByteBuffer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * The volume model's accessors against each other and against values set by hand: the bulk copy of stored values
 * equals the voxel-by-voxel read for every type, the size and the histogram's bin edges are exact, and the builder
 * takes its bounds and refuses what is past them.
 */
class VolumeModelTest {
    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void bulkCopyEqualsTheVoxelReads(VoxelType type) {
        Volume v = TestVolumes.random(7, 5, 3, type, 1, 0);
        assertEquals(7L * 5 * 3 * type.bytes(), v.byteCount());
        float[] all = new float[(int) v.voxelCount()];
        v.storedValues(0, all, all.length);
        float[] tail = new float[10];
        v.storedValues(v.voxelCount() - 10, tail, 10);
        // the copy is in float: exact for the types a float holds, the nearest float for the wider ones
        for (int n = 0; n < all.length; n++) assertEquals((float) v.stored(n), all[n], 0, type + " voxel " + n);
        if (type.fitsFloat()) {
            for (int n = 0; n < all.length; n++)
                assertEquals(v.stored(n), all[n], 0, type + " voxel " + n + " exactly");
        }
        for (int n = 0; n < 10; n++) assertEquals(all[all.length - 10 + n], tail[n], 0, type + " tail " + n);
    }

    @Test
    void signedAndUnsignedValuesReadAsTheirType() {
        assertTwoVoxels(VoxelType.UINT8, d -> d.put(0, (byte) 0xFF).put(1, (byte) 0x80), 255, 128);
        assertTwoVoxels(VoxelType.INT8, d -> d.put(0, (byte) 0xFF).put(1, (byte) 0x80), -1, -128);
        assertTwoVoxels(VoxelType.UINT16, d -> d.putShort(0, (short) 0xFFFF).putShort(2, (short) 0x8000), 65535, 32768);
        assertTwoVoxels(VoxelType.INT16, d -> d.putShort(0, (short) 0xFFFF).putShort(2, (short) 0x8000), -1, -32768);
    }

    /** A 2×1×1 volume of {@code type} whose bytes {@code fill} writes reads as {@code first, second}, and so ranges. */
    private static void assertTwoVoxels(
            VoxelType type, java.util.function.Consumer<ByteBuffer> fill, float first, float second) {
        Volume.Builder b = Volume.builder(2, 1, 1, type);
        fill.accept(b.allocate());
        Volume v = b.build();
        float[] got = new float[2];
        v.storedValues(0, got, 2);
        assertArrayEquals(new float[] {first, second}, got, type.toString());
        assertEquals(first, v.stored(0), 0, type.toString());
        assertEquals(Math.min(first, second), v.min(), 0, type + ": the range holds the type's reading");
        assertEquals(Math.max(first, second), v.max(), 0, type.toString());
    }

    @Test
    void histogramBinsSpanTheRangeWithTheMaximumInTheLastBin() {
        // physical values 2·s + 10 for stored 0, 1, 2, 3: 10, 12, 14, 16 over [10, 16]
        Volume.Builder b = Volume.builder(4, 1, 1, VoxelType.UINT8).rescale(2, 10);
        ByteBuffer d = b.allocate();
        for (int i = 0; i < 4; i++) d.put(i, (byte) i);
        Volume v = b.build();
        assertEquals(10, v.min(), 0);
        assertEquals(16, v.max(), 0);
        // 3 bins of width 2: [10,12) [12,14) [14,16]
        assertArrayEquals(new long[] {1, 1, 2}, v.histogram(3));
        assertArrayEquals(new long[] {1, 0, 1, 0, 1, 1}, v.histogram(6), "bin edges fall on the values");
        assertArrayEquals(new long[] {4}, v.histogram(1));
        Volume constant = Volume.builder(3, 1, 1, VoxelType.UINT8)
                .data(ByteBuffer.allocateDirect(3))
                .build();
        assertArrayEquals(new long[] {3, 0}, constant.histogram(2), "a constant volume counts in bin 0");
        assertThrows(IllegalArgumentException.class, () -> v.histogram(0));
    }

    @Test
    void builderTakesItsBoundsAndRefusesPastThem() {
        Volume one = Volume.builder(1, 1, 1, VoxelType.UINT8)
                .spacing(Double.MIN_VALUE, 1, 1)
                .data(ByteBuffer.allocateDirect(1))
                .build();
        assertEquals("1x1x1 " + VoxelType.UINT8.label() + " spacing " + Double.MIN_VALUE + "x1.0x1.0", one.toString());
        assertEquals(Double.MIN_VALUE, one.sx(), 0);
        assertThrows(IllegalArgumentException.class, () -> Volume.builder(0, 1, 1, VoxelType.UINT8));
        assertThrows(IllegalArgumentException.class, () -> Volume.builder(1, 0, 1, VoxelType.UINT8));
        assertThrows(IllegalArgumentException.class, () -> Volume.builder(1, 1, 0, VoxelType.UINT8));
        Volume.Builder b = Volume.builder(2, 2, 2, VoxelType.INT16);
        assertThrows(IllegalArgumentException.class, () -> b.spacing(0, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> b.spacing(1, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> b.spacing(1, 1, 0));
        assertThrows(IllegalArgumentException.class, () -> b.spacing(1, 1, Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> b.data(ByteBuffer.allocateDirect(15)));
        assertThrows(IllegalArgumentException.class, () -> b.data(ByteBuffer.allocateDirect(17)));
        assertEquals(16, b.allocate().capacity());
        assertThrows(
                IllegalArgumentException.class,
                () -> Volume.builder(65536, 65536, 1, VoxelType.UINT8).allocate(),
                "past the 2 GiB buffer limit");
    }
}
