package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Small DICOM series the test writes in each encoding the reader takes, read back voxel for voxel: without the
 * preamble, deflated, RLE Lossless of every sample width, JPEG baseline (lossy, so within a stated tolerance); and
 * the syntaxes refused, by name and with the tool that decompresses them.
 */
class DicomEncodingsTest {
    private static final int NX = 9, NY = 7, NZ = 5;

    @TempDir
    Path dir;

    @ParameterizedTest
    @EnumSource(DicomWriter.Syntax.class)
    void filesWithoutThePreambleRead(DicomWriter.Syntax syntax) throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        DicomWriter.series(v, dir, syntax.uid, syntax, false, DicomWriter.NATIVE, data -> {});
        assertEquals(v.data(), Volumes.read(dir).data());
        assertEquals(v.data(), Volumes.read(dir.resolve("slice0.dcm")).data(), "one file names its series");
    }

    /**
     * The parser reads a file a few kilobytes at a time: a header of many reads, with a long element to skip, a
     * sequence whose items cross read boundaries, and the rescale after them, reads as a short one does.
     */
    @ParameterizedTest
    @EnumSource(DicomWriter.Syntax.class)
    void headersLongerThanOneReadRead(DicomWriter.Syntax syntax) throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 2, -5);
        DicomBuilder[] items = new DicomBuilder[400];
        for (int n = 0; n < items.length; n++)
            items[n] = new DicomBuilder(syntax.explicit, syntax.order).text(0x00081150, "UI", "1.2.3." + n);
        DicomWriter.series(
                v,
                dir,
                syntax,
                data -> data.element(0x00291010, "OB", new byte[3 * 8192 + 17]).sequence(0x00081115, items));
        assertTrue(Files.size(dir.resolve("slice0.dcm")) > 4 * 8192 + v.nx() * v.ny() * 2, "headers of many reads");
        Volume read = Volumes.read(dir);
        assertEquals(v.data(), read.data());
        assertEquals(2, read.slope());
        assertEquals(-5, read.intercept());
    }

    @Test
    void aBareDataSetWithoutMetaGroupIsImplicitLittleEndian() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.UINT16, 1, 0);
        DicomWriter.series(
                v,
                dir,
                DicomWriter.Syntax.IMPLICIT_LITTLE.uid,
                DicomWriter.Syntax.IMPLICIT_LITTLE,
                false,
                DicomWriter.NATIVE,
                data -> {});
        for (int k = 0; k < NZ; k++) { // cut each file's meta group: what is left starts with (0008,0016)
            Path file = dir.resolve("slice" + k + ".dcm");
            byte[] bytes = Files.readAllBytes(file);
            int start = 0;
            while (!(bytes[start] == 0x08 && bytes[start + 1] == 0 && bytes[start + 2] == 0x16)) start++;
            Files.write(file, java.util.Arrays.copyOfRange(bytes, start, bytes.length));
        }
        assertEquals(v.data(), Volumes.read(dir).data());
    }

    @ParameterizedTest
    @EnumSource(
            value = VoxelType.class,
            names = {"UINT8", "INT16", "UINT16", "INT32"})
    void deflatedDataSetsRead(VoxelType type) throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, type, 1, 0);
        DicomWriter.series(
                v, dir, DicomBuilder.DEFLATED, DicomWriter.Syntax.EXPLICIT_LITTLE, true, DicomWriter.NATIVE, d -> {});
        assertEquals(v.data(), Volumes.read(dir).data());
    }

    @ParameterizedTest
    @EnumSource(
            value = VoxelType.class,
            names = {"UINT8", "INT8", "INT16", "UINT16", "INT32", "UINT32"})
    void rleLosslessReadsExactly(VoxelType type) throws Exception {
        // runs of repeats as well as literals: every other row constant
        Volume.Builder b = Volume.builder(NX, NY, NZ, type);
        ByteBuffer d = b.allocate();
        Volume random = TestVolumes.random(NX, NY, NZ, type, 1, 0);
        ByteBuffer r = random.data();
        for (int n = 0; n < NX * NY * NZ; n++) {
            boolean flat = n / NX % 2 == 1;
            if (type.bytes() == 1) d.put(flat ? 5 : r.get(n));
            else if (type.bytes() == 2) d.putShort(flat ? (short) -300 : r.getShort(2 * n));
            else d.putInt(flat ? -300_000 : r.getInt(4 * n));
        }
        Volume v = b.build();
        DicomWriter.series(
                v,
                dir,
                "1.2.840.10008.1.2.5",
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                (data, vol, slice) ->
                        data.encapsulated(DicomBuilder.rle(slice, vol.type().bytes())),
                data -> {});
        assertEquals(v.data(), Volumes.read(dir).data());
    }

    @Test
    void jpegBaselineReadsWithinItsLoss() throws Exception {
        // a smooth 8-bit ramp at the JDK writer's default quality: baseline JPEG is lossy, by a few levels here
        Volume.Builder b = Volume.builder(16, 16, 2, VoxelType.UINT8);
        ByteBuffer d = b.allocate();
        for (int n = 0; n < 16 * 16 * 2; n++) d.put((byte) (8 * (n % 16) + 4 * (n / 16 % 16)));
        Volume v = b.build();
        DicomWriter.series(
                v,
                dir,
                "1.2.840.10008.1.2.4.50",
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                (data, vol, slice) -> data.encapsulated(jpeg(slice, vol.nx(), vol.ny())),
                data -> {});
        Volume read = Volumes.read(dir);
        int worst = 0;
        for (int n = 0; n < v.voxelCount(); n++) worst = Math.max(worst, (int) Math.abs(read.stored(n) - v.stored(n)));
        assertTrue(worst <= 4, "largest error " + worst + " levels");
    }

    @ParameterizedTest
    @ValueSource(
            strings = {
                "1.2.840.10008.1.2.4.80",
                "1.2.840.10008.1.2.4.81",
                "1.2.840.10008.1.2.4.90",
                "1.2.840.10008.1.2.4.91"
            })
    void jpegLsAndJpeg2000AreRefusedNamingTheTool(String uid) throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        DicomWriter.series(
                v,
                dir,
                uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                (data, vol, slice) -> data.encapsulated(slice),
                data -> {});
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        String name = uid.contains(".4.8") ? "JPEG-LS" : "JPEG 2000";
        assertTrue(e.getMessage().contains(name) && e.getMessage().contains("gdcmconv --raw"), e.getMessage());
        if (name.equals("JPEG-LS")) assertTrue(e.getMessage().contains("dcmdjpls"), e.getMessage());
    }

    @Test
    void aCorruptRleFrameNamesTheFile() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        DicomWriter.series(
                v,
                dir,
                "1.2.840.10008.1.2.5",
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                (data, vol, slice) -> data.encapsulated(java.util.Arrays.copyOf(DicomBuilder.rle(slice, 2), 70)),
                data -> {});
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(e.getMessage().contains(".dcm") && e.getMessage().contains("RLE segment"), e.getMessage());
    }

    /**
     * A syntax that disagrees with how Pixel Data are stored is refused by name (the fuzzer found a native syntax
     * over fragments reaching the native read with a negative offset): native declared over encapsulated data, and
     * JPEG declared over a defined length.
     */
    @ParameterizedTest
    @ValueSource(strings = {"1.2.840.10008.1.2.1", "1.2.840.10008.1.2.4.50"})
    void pixelDataStoredAgainstTheSyntaxAreRefused(String uid) throws Exception {
        Volume v = TestVolumes.random(8, 8, 2, VoxelType.UINT8, 1, 0);
        boolean nativeSyntax = uid.endsWith(".1.2.1");
        DicomWriter.series(
                v,
                dir,
                uid,
                DicomWriter.Syntax.EXPLICIT_LITTLE,
                true,
                nativeSyntax
                        ? (data, vol, slice) -> data.encapsulated(jpeg(slice, vol.nx(), vol.ny()))
                        : DicomWriter.NATIVE,
                data -> {});
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(
                e.getMessage().contains(".dcm")
                        && e.getMessage().contains(nativeSyntax ? "encapsulated" : "native")
                        && e.getMessage().contains("transfer syntax"),
                e.getMessage());
    }

    /** An 8-bit grey baseline JPEG of the slice, at the JDK writer's default quality. */
    static byte[] jpeg(byte[] slice, int w, int h) {
        BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_BYTE_GRAY);
        image.getRaster().setDataElements(0, 0, w, h, slice);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            if (!ImageIO.write(image, "jpeg", out)) throw new AssertionError("no JPEG writer");
        } catch (java.io.IOException e) {
            throw new AssertionError(e);
        }
        if (out.size() % 2 == 1) out.write(0);
        return out.toByteArray();
    }
}
