package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.Random;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * {@link JpegDctDecoder} against libjpeg: pydicom's 12-bit JPEG Extended file and a 12-bit frame made here voxel
 * for voxel against libjpeg-turbo's 12-bit decode (checksums), 8-bit frames sample for sample against ImageIO (the JDK's libjpeg 6b, the same islow
 * inverse DCT), restart intervals and odd sizes included; and the refusals, each naming what is wrong.
 */
class JpegDctDecoderTest {
    private static final Path NAME = Path.of("frame.dcm");
    private static final String JPG_EXTENDED = "JPGExtended.dcm";

    @TempDir
    Path dir;

    @Test
    void jpgExtendedMatchesLibjpegVoxelForVoxel() throws Exception {
        Path file = dir.resolve(JPG_EXTENDED);
        try (InputStream in = getClass().getResourceAsStream(JPG_EXTENDED)) {
            Files.write(file, in.readAllBytes());
        }
        Volume v = Volumes.read(file);
        assertArrayEquals(new int[] {256, 1024, 1}, new int[] {v.nx(), v.ny(), v.nz()});
        assertEquals(2.26, v.sx(), 1e-12);
        ByteBuffer data = v.data().duplicate().order(ByteOrder.LITTLE_ENDIAN);
        long sum = 0;
        int min = Integer.MAX_VALUE, max = Integer.MIN_VALUE;
        for (int n = 0; n < v.voxelCount(); n++) {
            int s = data.getShort(2 * n) & 0xFFFF;
            sum += s;
            min = Math.min(min, s);
            max = Math.max(max, s);
        }
        byte[] bytes = new byte[(int) v.byteCount()];
        data.get(0, bytes);
        // libjpeg-turbo 3's 12-bit decoder (islow) through Python: imagecodecs.jpeg8_decode(frame) of the file's one
        // frame (pydicom.encaps.generate_frames), then hashlib.sha256(a.astype('<u2').tobytes()) and a.sum()
        assertEquals(
                LIBJPEG_TURBO_SHA256,
                HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes)));
        assertEquals(LIBJPEG_TURBO_SUM, sum);
        // pydicom with pylibjpeg-libjpeg (Thomas Richter's libjpeg, another IDCT) gives 0..264 too, sum 3770427
        assertEquals(0, min);
        assertEquals(264, max);
    }

    // computed as the comment in jpgExtendedMatchesLibjpegVoxelForVoxel says
    private static final String LIBJPEG_TURBO_SHA256 =
            "d30242775a414c01d616447854ebe3f2b20259822894bcd6891f879bcdcbf313";
    private static final long LIBJPEG_TURBO_SUM = 3767007;

    @Test
    void twelveBitPartialBlocksAndClampingMatchLibjpeg() throws Exception {
        byte[] jpeg;
        try (InputStream in = getClass().getResourceAsStream("ramp12.jpg")) {
            jpeg = in.readAllBytes();
        }
        assertTrue(JpegDctDecoder.decodesTwelveBit(jpeg));
        int[] samples = JpegDctDecoder.decode(NAME, jpeg, 37, 21, 16);
        ByteBuffer bytes = ByteBuffer.allocate(2 * samples.length).order(ByteOrder.LITTLE_ENDIAN);
        for (int s : samples) bytes.putShort((short) s);
        // libjpeg-turbo 3.1.3 through imagecodecs.jpeg8_decode, hashed as above: 36 samples clamp at 0, 179 at 4095
        assertEquals(
                "e3abe9be210a96d4c595d58b9431e503f68769061a809c6f41abe616b9f7c2d0",
                HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes.array())));
        assertEquals(36, Arrays.stream(samples).filter(s -> s == 0).count());
        assertEquals(179, Arrays.stream(samples).filter(s -> s == 4095).count());
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 3})
    void eightBitFramesMatchImageIoSampleForSample(int restartInterval) throws Exception {
        // a ramp with noise, 37x21 (partial blocks at both edges); at quality 0.3 the noise rings past 0 and 255, so
        // the range limit is exercised; ImageIO's JDK reader is libjpeg 6b with the islow IDCT, so no tolerance
        Random random = new Random(17);
        byte[] slice = new byte[37 * 21];
        for (int n = 0; n < slice.length; n++)
            slice[n] = (byte) Math.max(0, Math.min(255, 6 * (n % 37) + random.nextInt(80) - 40));
        for (float quality : new float[] {0.3f, 0.95f}) {
            byte[] jpeg = jpeg(slice, 37, 21, quality, restartInterval);
            assertEquals(restartInterval > 0, hasMarker(jpeg, 0xDD), "DRI written");
            int[] expected =
                    ImageIO.read(new ByteArrayInputStream(jpeg)).getRaster().getSamples(0, 0, 37, 21, 0, (int[]) null);
            assertArrayEquals(expected, JpegDctDecoder.decode(NAME, jpeg, 37, 21, 8), "quality " + quality);
            assertFalse(JpegDctDecoder.decodesTwelveBit(jpeg), "8-bit frames stay with ImageIO");
        }
    }

    @Test
    void refusalsNameWhatIsWrong() throws Exception {
        byte[] slice = new byte[16 * 16];
        new Random(3).nextBytes(slice);
        byte[] baseline = jpeg(slice, 16, 16, 0.75f, 0);
        assertRefused(baseline, 16, 8, 8, "is 16x16 where the header says 16x8");
        assertRefused(withStartOfFrame(baseline, 0xC9), 16, 16, 8, "arithmetic-coded JPEG");
        assertRefused(withStartOfFrame(baseline, 0xC2), 16, 16, 8, "progressive JPEG");
        assertRefused(withStartOfFrame(baseline, 0xC3), 16, 16, 8, "lossless JPEG");
        int sos = markerAt(baseline, 0xDA);
        assertRefused(Arrays.copyOf(baseline, sos + 16), 16, 16, 8, "ends inside its entropy-coded data");
        // 4 blocks need at least 8 bits: a frame that ends at its 10-byte scan header is refused before allocating
        assertRefused(Arrays.copyOf(baseline, sos + 10), 16, 16, 8, "0 bytes of coded data, too few");
        byte[] colour = encode(new BufferedImage(16, 16, BufferedImage.TYPE_3BYTE_BGR), 0.75f, 0);
        assertRefused(colour, 16, 16, 8, "3 components");
        byte[] badTable = baseline.clone();
        int dht = markerAt(badTable, 0xC4);
        // the standard DC table's counts are 0, 1, 5, ...: three of the 3-bit codes moved to 1 bit, where two fit
        badTable[dht + 5] += 3;
        badTable[dht + 7] -= 3;
        assertRefused(badTable, 16, 16, 8, "more codes than its lengths allow");
        byte[] twelve = withPrecision(baseline, 12);
        assertTrue(JpegDctDecoder.decodesTwelveBit(twelve));
        assertRefused(twelve, 16, 16, 8, "12-bit samples where Bits Allocated is 8");
        assertRefused(Arrays.copyOf(baseline, 40), 16, 16, 8, "does not fit");
    }

    private static void assertRefused(byte[] jpeg, int columns, int rows, int bits, String expected) {
        VolumeException e =
                assertThrows(VolumeException.class, () -> JpegDctDecoder.decode(NAME, jpeg, columns, rows, bits));
        assertTrue(e.getMessage().contains("frame.dcm") && e.getMessage().contains(expected), e.getMessage());
    }

    private static byte[] withStartOfFrame(byte[] jpeg, int marker) {
        byte[] out = jpeg.clone();
        out[markerAt(out, 0xC0) + 1] = (byte) marker;
        return out;
    }

    private static byte[] withPrecision(byte[] jpeg, int precision) {
        byte[] out = jpeg.clone();
        out[markerAt(out, 0xC0) + 4] = (byte) precision;
        return out;
    }

    private static boolean hasMarker(byte[] jpeg, int marker) {
        return markerAt(jpeg, marker) >= 0;
    }

    /** Where the segment with {@code marker} starts (its 0xFF), walking the segments before the scan; -1 if none. */
    private static int markerAt(byte[] jpeg, int marker) {
        for (int at = 2; at + 4 <= jpeg.length; at += 2 + ((jpeg[at + 2] & 0xFF) << 8 | jpeg[at + 3] & 0xFF)) {
            if ((jpeg[at + 1] & 0xFF) == marker) return at;
            if ((jpeg[at + 1] & 0xFF) == 0xDA) return -1;
        }
        return -1;
    }

    /** An 8-bit grey JPEG of {@code slice} from the JDK's writer, with a DRI segment when {@code restart > 0}. */
    private static byte[] jpeg(byte[] slice, int w, int h, float quality, int restart) throws IOException {
        BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_BYTE_GRAY);
        image.getRaster().setDataElements(0, 0, w, h, slice);
        return encode(image, quality, restart);
    }

    private static byte[] encode(BufferedImage image, float quality, int restart) throws IOException {
        ImageWriter writer = ImageIO.getImageWritersByFormatName("jpeg").next();
        ImageWriteParam param = writer.getDefaultWriteParam();
        param.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
        param.setCompressionQuality(quality);
        IIOMetadata meta = writer.getDefaultImageMetadata(new ImageTypeSpecifier(image), param);
        if (restart > 0) {
            String format = "javax_imageio_jpeg_image_1.0";
            IIOMetadataNode root = (IIOMetadataNode) meta.getAsTree(format);
            IIOMetadataNode markers = (IIOMetadataNode)
                    root.getElementsByTagName("markerSequence").item(0);
            IIOMetadataNode dri = new IIOMetadataNode("dri");
            dri.setAttribute("interval", Integer.toString(restart));
            markers.insertBefore(dri, markers.getElementsByTagName("sof").item(0));
            meta.setFromTree(format, root);
        }
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ImageOutputStream out = ImageIO.createImageOutputStream(bytes)) {
            writer.setOutput(out);
            writer.write(null, new IIOImage(image, null, meta), param);
        } finally {
            writer.dispose();
        }
        return bytes.toByteArray();
    }
}
