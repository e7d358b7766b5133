package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.TestVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * What DICOM pixels mean beyond their bytes, read as the standard says rather than as the bytes look: Bits Stored
 * (the sign bit of a 12-bit signed value, high bits that hold something else), a Modality LUT, the window, PALETTE
 * COLOR refused; multi-frame images with per-frame positions and time points; 1-bit samples; a folder of several
 * series.
 */
class DicomPixelMeaningTest {
    private static final int NX = 6, NY = 5, NZ = 4;
    private static final int BITS_STORED = 0x00280101;

    @TempDir
    Path dir;

    @Test
    void twelveBitSignedValuesCarryTheirSignInBit11() throws Exception {
        // raw 12-bit two's complement in 16 bits, the top four bits garbage: 0xF800 | 0x800 is -2048, 0x07FF is 2047
        Volume v = int16((n, s) -> (short) ((n % 3 == 0 ? 0xA000 : 0) | (s & 0x0FFF)));
        DicomWriter.series(
                v,
                dir,
                DicomWriter.Syntax.EXPLICIT_LITTLE.uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                DicomWriter.NATIVE,
                data -> data.us(BITS_STORED, 12));
        Volume read = Volumes.read(dir);
        for (int n = 0; n < read.voxelCount(); n++) {
            int twelve = (int) v.stored(n) & 0x0FFF;
            assertEquals(twelve >= 0x800 ? twelve - 0x1000 : twelve, read.stored(n), "voxel " + n);
        }
        assertTrue(read.min() >= -2048 && read.max() <= 2047, read.min() + ".." + read.max());
    }

    @Test
    void unsignedHighBitsAboveBitsStoredAreCleared() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.UINT16, 1, 0);
        DicomWriter.series(
                v,
                dir,
                DicomWriter.Syntax.EXPLICIT_BIG.uid,
                DicomWriter.Syntax.EXPLICIT_BIG,
                true,
                DicomWriter.NATIVE,
                data -> data.us(BITS_STORED, 10));
        Volume read = Volumes.read(dir);
        for (int n = 0; n < read.voxelCount(); n++)
            assertEquals((int) v.stored(n) & 0x3FF, read.stored(n), "voxel " + n);
    }

    @Test
    void theModalityLutGivesThePhysicalValues() throws Exception {
        // 12-bit signed stored values -2048..2047 through a LUT of 4096 entries starting at -2048: entry i is 16 i
        Volume v = int16((n, s) -> (short) ((s & 0x0FFF) << 20 >> 20));
        java.nio.ByteBuffer table = ByteBuffer.allocate(2 * 4096).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < 4096; i++) table.putShort((short) (16 * i));
        DicomWriter.series(
                v,
                dir,
                DicomWriter.Syntax.EXPLICIT_LITTLE.uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                DicomWriter.NATIVE,
                data -> data.us(BITS_STORED, 12)
                        .sequence(
                                0x00283000,
                                DicomBuilder.explicitLittle()
                                        .us(0x00283002, 4096, -2048 & 0xFFFF, 16)
                                        .element(0x00283006, "OW", table.array())));
        Volume read = Volumes.read(dir);
        assertEquals(VoxelType.UINT16, read.type());
        for (int n = 0; n < read.voxelCount(); n++)
            assertEquals(16 * (v.stored(n) + 2048), read.stored(n), "voxel " + n);
        assertEquals(16 * (v.min() + 2048), read.min());
    }

    @Test
    void windowCenterAndWidthAreOfferedAsTheWindow() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        DicomWriter.series(
                v,
                dir,
                DicomWriter.Syntax.EXPLICIT_LITTLE.uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                DicomWriter.NATIVE,
                data -> data.text(0x00281050, "DS", "40\\30").text(0x00281051, "DS", "401\\90"));
        // the standard's linear window: c - 0.5 ± (w - 1)/2, of the first pair
        assertEquals(new ValueRange(-160.5, 239.5), Volumes.read(dir).window().orElseThrow());
    }

    @Test
    void aNumberOfFramesThePixelDataCannotHoldIsRefusedBeforeAllocating() throws Exception {
        Volume v = TestVolumes.random(NX, NY, 1, VoxelType.INT16, 1, 0);
        DicomWriter.series(
                v,
                dir,
                DicomWriter.Syntax.EXPLICIT_LITTLE.uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                DicomWriter.NATIVE,
                data -> data.text(0x00280008, "IS", "2000000000"));
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(e.getMessage().contains("Number of Frames is 2000000000, more than its 60 bytes"), e.getMessage());
    }

    @Test
    void aWindowThatIsNoNumberIsNotOffered() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        DicomWriter.series(
                v,
                dir,
                DicomWriter.Syntax.EXPLICIT_LITTLE.uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                DicomWriter.NATIVE,
                data -> data.text(0x00281050, "DS", "NaN").text(0x00281051, "DS", "Infinity"));
        assertTrue(Volumes.read(dir).window().isEmpty());
    }

    @Test
    void paletteColourIsRefusedAsColour() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.UINT8, 1, 0);
        DicomWriter.series(
                v,
                dir,
                DicomWriter.Syntax.EXPLICIT_LITTLE.uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                DicomWriter.NATIVE,
                data -> data.text(0x00280004, "CS", "PALETTE COLOR"));
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(e.getMessage().contains("slice") && e.getMessage().contains("PALETTE COLOR"), e.getMessage());
    }

    @Test
    void aFolderOfSeveralSeriesReadsTheLargestOrTheOneAsked() throws Exception {
        Volume big = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        Volume small = TestVolumes.random(NX, NY, 2, VoxelType.INT16, 1, 0);
        Path a = Files.createDirectory(dir.resolve("a")), b = Files.createDirectory(dir.resolve("b"));
        DicomWriter.series(big, a, DicomWriter.Syntax.EXPLICIT_LITTLE);
        DicomWriter.series(
                small,
                b,
                DicomWriter.Syntax.EXPLICIT_LITTLE.uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                DicomWriter.NATIVE,
                data -> data.text(0x0020000E, "UI", "9.9.9"));
        Path mixed = Files.createDirectory(dir.resolve("mixed"));
        for (Path folder : List.of(a, b)) {
            try (var files = Files.list(folder)) {
                for (Path f : (Iterable<Path>) files::iterator)
                    Files.copy(
                            f,
                            mixed.resolve(folder.getFileName() + f.getFileName().toString()));
            }
        }
        Volume largest = Volumes.read(mixed);
        assertEquals(big.data(), largest.data());
        assertTrue(
                largest.warnings().get(0).contains("1.2.3.4.5 (4 files, 4 frames), 9.9.9 (2 files, 2 frames)"),
                largest.warnings().toString());
        assertEquals(
                small.data(),
                Volumes.read(mixed, ReadOptions.builder().series("9.9.9").build())
                        .data());
        assertEquals(
                List.of(new DicomSeriesSummary("1.2.3.4.5", 4, 4, null), new DicomSeriesSummary("9.9.9", 2, 2, null)),
                Volumes.dicomSeries(mixed));
        VolumeException e = assertThrows(
                VolumeException.class,
                () -> Volumes.read(mixed, ReadOptions.builder().series("1.1").build()));
        assertTrue(e.getMessage().contains("no series 1.1") && e.getMessage().contains("9.9.9"), e.getMessage());
    }

    @Test
    void anEnhancedMultiFrameImageIsOrderedByItsPlanePositions() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        // frames stored in the order 2, 0, 3, 1 of their positions along z, each named in its functional group
        int[] order = {2, 0, 3, 1};
        ByteBuffer pixels = ByteBuffer.allocate((int) v.byteCount()).order(ByteOrder.LITTLE_ENDIAN);
        DicomBuilder[] frames = new DicomBuilder[NZ];
        for (int f = 0; f < NZ; f++) {
            ByteBuffer slice = v.data().position(order[f] * NX * NY * 2).limit((order[f] + 1) * NX * NY * 2);
            pixels.put(slice);
            frames[f] = DicomBuilder.explicitLittle()
                    .sequence(
                            0x00209113,
                            DicomBuilder.explicitLittle().text(0x00200032, "DS", "0\\0\\" + (10 + 2.5 * order[f])));
        }
        writeMultiFrame(v, NZ, pixels.array(), 16, frames);
        Volume read = Volumes.read(dir);
        assertEquals(v.data(), read.data());
        assertEquals(2.5, read.sz(), 1e-12);
        assertEquals(0.5, read.sx(), 1e-12);
        assertEquals(0.75, read.sy(), 1e-12);
    }

    @Test
    void framesThatRepeatAPositionAreTimePoints() throws Exception {
        Volume t0 = TestVolumes.random(NX, NY, 2, VoxelType.INT16, 1, 0);
        Volume t1 = TestVolumes.random(NX, NY, 2, VoxelType.UINT16, 1, 0); // other bytes, read as int16
        ByteBuffer pixels = ByteBuffer.allocate(4 * NX * NY * 2).order(ByteOrder.LITTLE_ENDIAN);
        DicomBuilder[] frames = new DicomBuilder[4];
        for (int f = 0; f < 4; f++) { // z0 t0, z0 t1, z1 t0, z1 t1
            Volume source = f % 2 == 0 ? t0 : t1;
            int k = f / 2;
            pixels.put(source.data().position(k * NX * NY * 2).limit((k + 1) * NX * NY * 2));
            frames[f] = DicomBuilder.explicitLittle()
                    .sequence(0x00209113, DicomBuilder.explicitLittle().text(0x00200032, "DS", "0\\0\\" + 3 * k));
        }
        writeMultiFrame(t0, 4, pixels.array(), 16, frames);
        assertEquals(t0.data(), Volumes.read(dir).data());
        assertEquals(
                t1.data(),
                Volumes.read(dir, ReadOptions.builder().frame(1).build()).data());
        VolumeException e = assertThrows(
                VolumeException.class,
                () -> Volumes.read(dir, ReadOptions.builder().frame(2).build()));
        assertTrue(e.getMessage().contains("--frame 0 to 1"), e.getMessage());
    }

    @Test
    void oneBitFramesUnpackEvenAcrossBytes() throws Exception {
        // 6x5 = 30 bits a frame, so frames 1..3 start inside a byte; pixel n of the whole run is bit n % 8 of byte n /
        // 8
        int frames = 4, bits = NX * NY * frames;
        byte[] packed = new byte[(bits + 7) / 8 + 1];
        java.util.Random random = new java.util.Random(3);
        boolean[] set = new boolean[bits];
        for (int n = 0; n < bits; n++) {
            set[n] = random.nextBoolean();
            if (set[n]) packed[n / 8] |= (byte) (1 << (n % 8));
        }
        DicomBuilder[] groups = new DicomBuilder[frames];
        for (int f = 0; f < frames; f++) {
            groups[f] = DicomBuilder.explicitLittle()
                    .sequence(0x00209113, DicomBuilder.explicitLittle().text(0x00200032, "DS", "0\\0\\" + f));
        }
        writeMultiFrame(
                Volume.builder(NX, NY, 1, VoxelType.UINT8)
                        .spacing(0.5, 0.75, 1)
                        .data(ByteBuffer.allocateDirect(NX * NY))
                        .build(),
                frames,
                packed,
                1,
                groups);
        Volume read = Volumes.read(dir);
        assertEquals(VoxelType.UINT8, read.type());
        for (int n = 0; n < bits; n++) assertEquals(set[n] ? 1 : 0, read.stored(n), "pixel " + n);
    }

    private void writeMultiFrame(Volume v, int frames, byte[] pixels, int bits, DicomBuilder... perFrame)
            throws Exception {
        Files.write(dir.resolve("multiframe.dcm"), enhancedImage(v, frames, pixels, bits, perFrame));
    }

    /** An enhanced image file: {@code frames} frames of {@code v}'s rows, columns and type, per-frame groups given. */
    static byte[] enhancedImage(Volume v, int frames, byte[] pixels, int bits, DicomBuilder... perFrame) {
        DicomBuilder data = DicomBuilder.explicitLittle()
                .text(0x00080016, "UI", "1.2.840.10008.5.1.4.1.1.2.1")
                .text(0x0020000E, "UI", "4.5.6")
                .text(0x00280008, "IS", String.valueOf(frames))
                .us(0x00280010, v.ny())
                .us(0x00280011, v.nx())
                .us(0x00280100, bits)
                .us(BITS_STORED, bits)
                .us(0x00280103, v.type().isSigned() ? 1 : 0)
                .sequence(
                        0x52009229,
                        DicomBuilder.explicitLittle()
                                .sequence(
                                        0x00209116,
                                        DicomBuilder.explicitLittle().text(0x00200037, "DS", "1\\0\\0\\0\\1\\0"))
                                .sequence(
                                        0x00289110,
                                        DicomBuilder.explicitLittle().text(0x00280030, "DS", v.sy() + "\\" + v.sx())))
                .sequence(0x52009230, perFrame)
                .element(
                        0x7FE00010,
                        bits == 1 ? "OB" : "OW",
                        pixels.length % 2 == 0 ? pixels : java.util.Arrays.copyOf(pixels, pixels.length + 1));
        return DicomBuilder.file(DicomWriter.Syntax.EXPLICIT_LITTLE.uid, data.bytes(), true);
    }

    /** Stored values of a random int16 volume made over by {@code f(n, s)}. */
    private static Volume int16(java.util.function.IntBinaryOperator f) {
        Volume random = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        Volume.Builder b = Volume.builder(NX, NY, NZ, VoxelType.INT16).spacing(random.sx(), random.sy(), random.sz());
        ByteBuffer d = b.allocate();
        for (int n = 0; n < NX * NY * NZ; n++) d.putShort((short) f.applyAsInt(n, (int) random.stored(n)));
        return b.build();
    }
}
