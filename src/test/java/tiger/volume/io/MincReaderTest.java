package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static tiger.volume.io.BadInputTest.assertFails;

import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Mat4;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * MINC 1 read against numbers worked out by hand from small written files (MINC's scaling, dimension order and
 * affine) and against nibabel 5.5's reading of two files it ships. Integer images come out as float32, so values
 * are compared within float32's rounding: 2^-24 of their size, bounded here by 1e-6 for values below 10 and
 * 4e-6 for those up to 60.
 */
class MincReaderTest {
    private static final List<String> ZYX = List.of("zspace", "yspace", "xspace");

    @TempDir
    Path dir;

    @Test
    void perSliceScaleAfterClippingToTheValidRange() throws Exception {
        short[] raw = {-200, -100, 0, 500, 1000, 2000, 7, -7, 100, 200, 300, 400, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12
        };
        double[] max = {10, 20, 60}, min = {0, -5, 1};
        Path file = dir.resolve("scaled.mnc");
        new MincWriter()
                .dimension("zspace", 3)
                .dimension("yspace", 2)
                .dimension("xspace", 4)
                .scale("image-max", List.of("zspace"), max)
                .scale("image-min", List.of("zspace"), min)
                .image(
                        ZYX,
                        MincWriter.SHORT,
                        Map.of("signtype", "signed__", "valid_range", new double[] {-100, 1000}),
                        shorts(raw))
                .write(file);
        Volume v = Volumes.read(file);
        assertEquals(VoxelType.FLOAT32, v.type());
        assertArrayEquals(new int[] {4, 2, 3}, new int[] {v.nx(), v.ny(), v.nz()});
        for (int n = 0; n < raw.length; n++) {
            int z = n / 8;
            double clipped = Math.max(-100, Math.min(1000, raw[n]));
            double expected = (clipped + 100) / 1100 * (max[z] - min[z]) + min[z];
            assertEquals(expected, v.value(n % 4, n / 4 % 2, z), 4e-6, "voxel " + n);
        }
    }

    @Test
    void fastestDimensionIsXAndTheAffineFollowsEachAxis() throws Exception {
        double[] ycos = {0, 0.8, 0.6}, zcos = {0, -0.6, 0.8};
        byte[] raw = new byte[2 * 3 * 4];
        for (int n = 0; n < raw.length; n++) raw[n] = (byte) (10 * n);
        Path file = dir.resolve("xzy.mnc");
        new MincWriter()
                .dimension("xspace", 2)
                .dimension("zspace", 3)
                .dimension("yspace", 4)
                .axis("xspace", -2.0, 10.0, null)
                .axis("yspace", 3.0, -4.0, ycos)
                .axis("zspace", 0.5, 1.0, zcos)
                .image(List.of("xspace", "zspace", "yspace"), MincWriter.BYTE, Map.of(), raw)
                .write(file);
        Volume v = Volumes.read(file);
        assertArrayEquals(new int[] {4, 3, 2}, new int[] {v.nx(), v.ny(), v.nz()});
        assertArrayEquals(new double[] {3, 0.5, 2}, new double[] {v.sx(), v.sy(), v.sz()});
        // file index (x 1, z 2, y 3) is voxel (3, 2, 1); unsigned bytes by default, 0..255 onto MINC's 0..1
        assertEquals((raw[1 * 12 + 2 * 4 + 3] & 0xff) / 255.0, v.value(3, 2, 1), 1e-6);
        Mat4 expected = Mat4.ofRows(
                0,
                0,
                -2,
                10 - 0 * 0,
                0.8 * 3,
                -0.6 * 0.5,
                0,
                0.8 * -4 + -0.6 * 1,
                0.6 * 3,
                0.8 * 0.5,
                0,
                0.6 * -4 + 0.8 * 1,
                0,
                0,
                0,
                1);
        assertMatrix(expected, v.affine().orElseThrow());
    }

    @Test
    void aTimePointIsReadWithItsOwnSliceScale() throws Exception {
        byte[] raw = new byte[2 * 2 * 2 * 2];
        for (int n = 0; n < raw.length; n++) raw[n] = (byte) (n - 8);
        Path file = dir.resolve("4d.mnc");
        new MincWriter()
                .dimension("time", 2)
                .dimension("zspace", 2)
                .dimension("yspace", 2)
                .dimension("xspace", 2)
                .scale("image-max", List.of("time", "zspace"), 1, 2, 3, 4)
                .scale("image-min", List.of("time", "zspace"), 0, 0, -1, -2)
                .image(
                        List.of("time", "zspace", "yspace", "xspace"),
                        MincWriter.BYTE,
                        Map.of("signtype", "signed__"),
                        raw)
                .write(file);
        Volume v = Volumes.read(file, ReadOptions.builder().frame(1).build());
        for (int n = 0; n < 8; n++) {
            int z = n / 4;
            double hi = z == 0 ? 3 : 4, lo = z == 0 ? -1 : -2;
            double expected = (raw[8 + n] + 128) / 255.0 * (hi - lo) + lo;
            assertEquals(expected, v.value(n % 2, n / 2 % 2, z), 1e-6, "voxel " + n);
        }
        assertFails(file, ReadOptions.builder().frame(2).build(), file, "--frame takes 0 to 1, not 2");
    }

    @Test
    void floatImagesAreReadAsStoredFromCdf2() throws Exception {
        ByteBuffer data = ByteBuffer.allocate(8 * 4);
        for (int n = 0; n < 8; n++) data.putFloat(n * 1.5f - 3);
        Path file = dir.resolve("float.mnc");
        new MincWriter()
                .offsets64()
                .dimension("zspace", 2)
                .dimension("yspace", 2)
                .dimension("xspace", 2)
                .scale("image-max", List.of(), 100)
                .scale("image-min", List.of(), 50)
                .image(ZYX, MincWriter.FLOAT, Map.of(), data.array())
                .write(file);
        Volume v = Volumes.read(file);
        assertEquals(VoxelType.FLOAT32, v.type());
        for (int n = 0; n < 8; n++) assertEquals(n * 1.5 - 3, v.value(n % 2, n / 2 % 2, n / 4), 0);
    }

    /** nibabel 5.5's {@code np.asanyarray(img.dataobj)}, its array indices reversed to Tiger's x, y, z. */
    @Test
    void shippedFilesReadAsNibabelReadsThem() throws Exception {
        Mat4 affine = Mat4.ofRows(2, 0, 0, -20, 0, 2, 0, -20, 0, 0, 2, -10, 0, 0, 0, 1);
        Volume tiny = Volumes.read(resource("tiny.mnc"));
        assertArrayEquals(new int[] {20, 20, 10}, new int[] {tiny.nx(), tiny.ny(), tiny.nz()});
        assertEquals(0.20784313725490194, tiny.min(), 1e-6);
        assertEquals(0.7490196078431373, tiny.max(), 1e-6);
        assertEquals(0.6506574394463668, tiny.value(7, 5, 3), 1e-6);
        assertMatrix(affine, tiny.affine().orElseThrow());
        Volume second = Volumes.read(
                resource("minc1_4d.mnc"), ReadOptions.builder().frame(1).build());
        assertEquals(0.4156862745098039, second.min(), 1e-6);
        assertEquals(1.4980392156862745, second.max(), 1e-6);
        assertEquals(1.3013148788927336, second.value(7, 5, 3), 1e-6);
        assertMatrix(affine, second.affine().orElseThrow());
    }

    @Test
    void brokenHeadersAndWhatIsNotReadAreRefusedByName() throws Exception {
        byte[] tiny = Files.readAllBytes(resource("tiny.mnc"));
        Path file = dir.resolve("bad.mnc");
        Files.write(file, Arrays.copyOf(tiny, 200));
        assertFails(file, ReadOptions.defaults(), file, "(truncated or broken header)");
        byte[] lying = tiny.clone();
        ByteBuffer.wrap(lying).putInt(12, Integer.MAX_VALUE); // the dimension count
        Files.write(file, lying);
        assertFails(file, ReadOptions.defaults(), file, "header says 2147483647 dimension list");
        Files.write(file, Arrays.copyOf(tiny, tiny.length - 100));
        assertFails(file, ReadOptions.defaults(), file, "runs past the file's 7272 bytes (truncated?)");
        byte[] cdf5 = tiny.clone();
        cdf5[3] = 5;
        Files.write(file, cdf5);
        assertFails(file, ReadOptions.defaults(), file, "is NetCDF CDF-5");
        Files.write(file, FormatWriters.concat(new byte[] {(byte) 0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'}, tiny));
        assertFails(file, ReadOptions.defaults(), file, "is MINC 2 (HDF5), which Tiger does not read: convert it");

        new MincWriter().dimension("xspace", 2).write(file);
        assertFails(file, ReadOptions.defaults(), file, "without an 'image' variable");
        new MincWriter()
                .dimension("yspace", 1)
                .dimension("xspace", 1)
                .dimension("vector_dimension", 3)
                .image(List.of("yspace", "xspace", "vector_dimension"), MincWriter.BYTE, Map.of(), new byte[3])
                .write(file);
        assertFails(file, ReadOptions.defaults(), file, "only xspace, yspace, zspace (in any order)");
        new MincWriter()
                .dimension("zspace", 1)
                .dimension("xspace", 1)
                .image(List.of("zspace", "zspace", "xspace"), MincWriter.BYTE, Map.of(), new byte[1])
                .write(file);
        assertFails(file, ReadOptions.defaults(), file, "only xspace, yspace, zspace (in any order)");
        new MincWriter()
                .dimension("zspace", 1)
                .dimension("yspace", 2)
                .dimension("xspace", 1)
                .scale("image-max", List.of("yspace"), 1, 2)
                .image(ZYX, MincWriter.BYTE, Map.of(), new byte[2])
                .write(file);
        assertFails(file, ReadOptions.defaults(), file, "MINC scales whole slices");
        new MincWriter()
                .dimension("zspace", 0)
                .dimension("yspace", 1)
                .dimension("xspace", 1)
                .image(ZYX, MincWriter.BYTE, Map.of(), new byte[0])
                .write(file);
        assertFails(file, ReadOptions.defaults(), file, "image runs along NetCDF's record dimension");
        new MincWriter() // a fuzzing finding: image-max beyond float32 made infinite voxels
                .dimension("zspace", 1)
                .dimension("yspace", 1)
                .dimension("xspace", 1)
                .scale("image-max", List.of(), 1e300)
                .image(ZYX, MincWriter.BYTE, Map.of(), new byte[] {1})
                .write(file);
        assertFails(file, ReadOptions.defaults(), file, "image-max holds 1.0E300, not a number float32 can hold");
    }

    /** A MINC file shipped in the test resources, {@code ATTRIBUTION.md} beside them. */
    static Path resource(String name) {
        try {
            return Path.of(MincReaderTest.class.getResource("minc/" + name).toURI());
        } catch (java.net.URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    private static byte[] shorts(short[] values) {
        ByteBuffer bytes = ByteBuffer.allocate(values.length * 2);
        for (short s : values) bytes.putShort(s);
        return bytes.array();
    }

    private static void assertMatrix(Mat4 expected, Mat4 actual) {
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++)
                assertEquals(expected.get(r, c), actual.get(r, c), 1e-12, "[" + r + "][" + c + "]");
        }
    }
}
