package tiger.volume.io;

import static tiger.volume.TestVolumes.storedBytes;
import static tiger.volume.io.FormatWriters.concat;

import com.code_intelligence.jazzer.api.FuzzedDataProvider;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Fuzzes the decoders and parsers that came with compressed, multi-frame and NIfTI-2/Analyze data the way
 * {@link HeaderFuzzTest} fuzzes the headers (same damage, same rule: read, or fail with a VolumeException): the RLE
 * decoder, the JPEG path through ImageIO, the 12-bit JPEG decoder (behind DICOM and alone), an enhanced multi-frame image's functional groups with a Modality LUT,
 * a NIfTI-2 file and an Analyze pair. {@code ./tiger fuzz} runs each for its {@code maxDuration}.
 */
class DecoderFuzzTest {
    private static final Volume SEED = TestVolumes.random(5, 4, 3, VoxelType.INT16, 1, 0);
    private static final Volume SEED_8BIT = TestVolumes.random(8, 8, 2, VoxelType.UINT8, 1, 0);

    @FuzzTest(maxDuration = "60s")
    void rle(FuzzedDataProvider edits) throws IOException {
        damagedSeries(
                edits,
                SEED,
                "1.2.840.10008.1.2.5",
                (data, v, slice) ->
                        data.encapsulated(DicomBuilder.rle(slice, v.type().bytes())));
    }

    @FuzzTest(maxDuration = "60s")
    void jpeg(FuzzedDataProvider edits) throws IOException {
        damagedSeries(
                edits,
                SEED_8BIT,
                "1.2.840.10008.1.2.4.50",
                (data, v, slice) -> data.encapsulated(DicomEncodingsTest.jpeg(slice, v.nx(), v.ny())));
    }

    /** pydicom's 12-bit JPEG Extended image (test resources), damaged: {@link JpegDctDecoder} behind the DICOM reader. */
    @FuzzTest(maxDuration = "60s")
    void jpegExtended(FuzzedDataProvider edits) throws IOException {
        byte[] seed = resource("JPGExtended.dcm");
        HeaderFuzzTest.readDamaged(edits, "JPGExtended.dcm", f -> Files.write(f, seed));
    }

    /**
     * A small 12-bit frame (test resources), damaged and given to {@link JpegDctDecoder} alone: hundreds of times
     * more inputs a second than through a DICOM file, for its markers, tables and codes.
     */
    @FuzzTest(maxDuration = "60s")
    void jpegDctFrame(FuzzedDataProvider edits) throws IOException {
        byte[] seed = resource("ramp12.jpg");
        Path folder = Files.createTempDirectory("fuzz-jpeg");
        try {
            Path file = folder.resolve("ramp12.jpg");
            Files.write(file, seed);
            HeaderFuzzTest.damage(file, edits);
            JpegDctDecoder.decode(file, Files.readAllBytes(file), 37, 21, 16);
        } catch (VolumeException expected) {
            // bad input reported as it should be
        } finally {
            HeaderFuzzTest.delete(folder);
        }
    }

    private static byte[] resource(String name) throws IOException {
        try (java.io.InputStream in = DecoderFuzzTest.class.getResourceAsStream(name)) {
            return in.readAllBytes();
        }
    }

    @FuzzTest(maxDuration = "60s")
    void enhancedMultiFrame(FuzzedDataProvider edits) throws IOException {
        HeaderFuzzTest.readDamaged(edits, "multiframe.dcm", f -> {
            DicomBuilder[] frames = new DicomBuilder[SEED.nz()];
            for (int k = 0; k < frames.length; k++) {
                frames[k] = DicomBuilder.explicitLittle()
                        .sequence(0x00209113, DicomBuilder.explicitLittle().text(0x00200032, "DS", "0\\0\\" + (2 - k)));
            }
            ByteBuffer lut = ByteBuffer.allocate(8)
                    .order(ByteOrder.LITTLE_ENDIAN)
                    .putShort((short) 1)
                    .putShort((short) 9)
                    .putShort((short) 90)
                    .putShort((short) 900);
            byte[] image = DicomPixelMeaningTest.enhancedImage(
                    SEED, frames.length, storedBytes(SEED, ByteOrder.LITTLE_ENDIAN), 16, frames);
            // the LUT sequence goes in as one more top-level element, before Pixel Data
            int pixels = image.length - (int) SEED.byteCount() - 12;
            byte[] sequence = DicomBuilder.explicitLittle()
                    .sequence(
                            0x00283000,
                            DicomBuilder.explicitLittle()
                                    .us(0x00283002, 4, -1 & 0xFFFF, 16)
                                    .element(0x00283006, "OW", lut.array()))
                    .bytes();
            Files.write(
                    f,
                    concat(
                            concat(java.util.Arrays.copyOf(image, pixels), sequence),
                            java.util.Arrays.copyOfRange(image, pixels, image.length)));
        });
    }

    @FuzzTest(maxDuration = "60s")
    void nifti2(FuzzedDataProvider edits) throws IOException {
        HeaderFuzzTest.readDamaged(
                edits,
                "v.nii",
                f -> Files.write(
                        f,
                        concat(
                                NiftiVariantsTest.nifti2(SEED, ByteOrder.LITTLE_ENDIAN, "n+2", 544, 2, 1, 0),
                                concat(
                                        storedBytes(SEED, ByteOrder.LITTLE_ENDIAN),
                                        storedBytes(SEED, ByteOrder.LITTLE_ENDIAN)))));
    }

    @FuzzTest(maxDuration = "60s")
    void analyze(FuzzedDataProvider edits) throws IOException {
        HeaderFuzzTest.readDamaged(edits, "v.hdr", f -> {
            FormatWriters.niftiPair(SEED, f, ByteOrder.BIG_ENDIAN);
            byte[] header = Files.readAllBytes(f);
            java.util.Arrays.fill(header, 344, 348, (byte) 0); // no magic: Analyze 7.5
            Files.write(f, header);
        });
    }

    /** A small DICOM series encoded by {@code pixels}, one of its files damaged, then read as a folder. */
    private static void damagedSeries(
            FuzzedDataProvider edits, Volume seed, String syntax, DicomWriter.PixelWriter pixels) throws IOException {
        Path folder = Files.createTempDirectory("fuzz-dicom");
        try {
            DicomWriter.series(
                    seed, folder, syntax, DicomWriter.Syntax.EXPLICIT_LITTLE, edits.consumeBoolean(), pixels, d -> {});
            HeaderFuzzTest.damage(folder.resolve("slice1.dcm"), edits);
            HeaderFuzzTest.read(folder);
        } finally {
            HeaderFuzzTest.delete(folder);
        }
    }
}
