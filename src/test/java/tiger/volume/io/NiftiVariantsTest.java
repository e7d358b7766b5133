package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.volume.TestVolumes.storedBytes;
import static tiger.volume.io.FormatWriters.concat;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * The NIfTI family beyond NIfTI-1 3D: NIfTI-2 single files and pairs in both byte orders, Analyze 7.5 pairs (with
 * SPM's scale factor), and 4D files read one time point at a time.
 */
class NiftiVariantsTest {
    private static final int NX = 7, NY = 5, NZ = 3;
    private static final Map<VoxelType, Integer> DATATYPES = Map.of(
            VoxelType.UINT8,
            2,
            VoxelType.INT16,
            4,
            VoxelType.INT32,
            8,
            VoxelType.FLOAT32,
            16,
            VoxelType.FLOAT64,
            64,
            VoxelType.UINT16,
            512);

    @TempDir
    Path dir;

    @ParameterizedTest
    @EnumSource(
            value = VoxelType.class,
            names = {"INT16", "INT32", "FLOAT64"})
    void nifti2SingleFilesAndPairsRead(VoxelType type) throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, type, 1, 0);
        for (ByteOrder order : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
            Path single = dir.resolve("v.nii");
            Files.write(single, concat(nifti2(v, order, "n+2", 544, 1, 2, 0.5), storedBytes(v, order)));
            Volume read = Volumes.read(single);
            assertEquals(v.data(), read.data(), order + " single file");
            assertEquals(2, read.slope());
            assertEquals(0.5, read.intercept());
            assertEquals(v.sz(), read.sz(), 1e-12);
            Path header = dir.resolve("p.hdr");
            Files.write(header, nifti2(v, order, "ni2", 0, 1, 0, 0));
            Files.write(dir.resolve("p.img"), storedBytes(v, order));
            assertEquals(v.data(), Volumes.read(header).data(), order + " pair");
        }
    }

    @Test
    void analyzePairsReadWithSpmsScaleFactor() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        ByteBuffer h = ByteBuffer.allocate(348).order(ByteOrder.BIG_ENDIAN);
        h.putInt(0, 348)
                .putShort(40, (short) 3)
                .putShort(42, (short) NX)
                .putShort(44, (short) NY)
                .putShort(46, (short) NZ);
        h.putShort(70, (short) 4).putShort(72, (short) 16);
        h.putFloat(80, (float) v.sx())
                .putFloat(84, (float) v.sy())
                .putFloat(88, (float) v.sz())
                .putFloat(112, 0.25f);
        Path header = dir.resolve("spm.hdr");
        Files.write(header, h.array());
        Files.write(dir.resolve("spm.img"), storedBytes(v, ByteOrder.BIG_ENDIAN));
        Volume read = Volumes.read(header);
        assertEquals(v.data(), read.data());
        assertEquals(0.25, read.slope());
        assertEquals(0, read.intercept());
        VolumeException e = assertThrows(VolumeException.class, () -> {
            Path nii = dir.resolve("nomagic.nii");
            Files.write(nii, concat(concat(h.array(), new byte[4]), storedBytes(v, ByteOrder.BIG_ENDIAN)));
            Volumes.read(nii);
        });
        assertTrue(e.getMessage().contains("neither n+1 nor ni1"), e.getMessage());
    }

    @Test
    void aFourDimensionalFileReadsTheTimePointAsked() throws Exception {
        Volume t0 = TestVolumes.random(NX, NY, NZ, VoxelType.FLOAT32, 1, 0);
        Volume t1 = TestVolumes.random(NX, NY, NZ + 1, VoxelType.FLOAT32, 1, 0); // other values; its first NZ slices
        byte[] second = java.util.Arrays.copyOf(storedBytes(t1, ByteOrder.LITTLE_ENDIAN), (int) t0.byteCount());
        Path file = dir.resolve("4d.nii");
        Files.write(
                file,
                concat(
                        concat(
                                nifti2(t0, ByteOrder.LITTLE_ENDIAN, "n+2", 544, 2, 1, 0),
                                storedBytes(t0, ByteOrder.LITTLE_ENDIAN)),
                        second));
        assertEquals(t0.data(), Volumes.read(file).data());
        assertEquals(
                ByteBuffer.wrap(second).order(ByteOrder.LITTLE_ENDIAN),
                Volumes.read(file, ReadOptions.builder().frame(1).build()).data());
        VolumeException e = assertThrows(
                VolumeException.class,
                () -> Volumes.read(file, ReadOptions.builder().frame(2).build()));
        assertTrue(e.getMessage().contains("2 time point(s); --frame takes 0 to 1"), e.getMessage());
    }

    /** A NIfTI-2 header (and the 4 bytes of an empty extension for a single file) of {@code times} time points. */
    static byte[] nifti2(
            Volume v, ByteOrder order, String magic, int voxOffset, int times, double slope, double inter) {
        ByteBuffer h = ByteBuffer.allocate(voxOffset == 0 ? 540 : voxOffset).order(order);
        h.putInt(0, 540)
                .put(4, (byte) magic.charAt(0))
                .put(5, (byte) magic.charAt(1))
                .put(6, (byte) magic.charAt(2));
        h.put(8, (byte) '\r').put(9, (byte) '\n').put(10, (byte) 0x1A).put(11, (byte) '\n');
        h.putShort(12, (short) (int) DATATYPES.get(v.type()))
                .putShort(14, (short) (8 * v.type().bytes()));
        long[] dims = {times > 1 ? 4 : 3, v.nx(), v.ny(), v.nz(), times, 1, 1, 1};
        for (int d = 0; d < 8; d++) h.putLong(16 + 8 * d, dims[d]);
        double[] pixdim = {1, v.sx(), v.sy(), v.sz(), 1, 1, 1, 1};
        for (int d = 0; d < 8; d++) h.putDouble(104 + 8 * d, pixdim[d]);
        h.putLong(168, voxOffset).putDouble(176, slope).putDouble(184, inter);
        return h.array();
    }
}
