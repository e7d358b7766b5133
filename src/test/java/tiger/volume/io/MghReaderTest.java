package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.volume.TestVolumes.storedBytes;
import static tiger.volume.io.FormatWriters.concat;

import java.net.URISyntaxException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Mat4;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * FreeSurfer MGH/MGZ: nibabel's {@code test.mgz} reads as nibabel reads it (dims, affine, min, max, mean of both
 * time points), and small hand-written files give back their voxels, spacing and the affine that the header's
 * Mdc, spacing and c_ras define; broken headers fail naming what is wrong.
 */
class MghReaderTest {
    private static final int NX = 7, NY = 5, NZ = 3;
    /** Voxels for {@link #header} of type 4 (int16). */
    static final Volume SEED = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);

    @TempDir
    Path dir;

    /** nibabel 5.5 on test.mgz: its affine and, per time point, min, max and mean of the float32 voxels. */
    @Test
    void nibabelsTestFileReadsAsNibabelReadsIt() throws Exception {
        Path file = resource("nibabel/test.mgz");
        double[][] stats = {
            {-1.7049814462661743, 2.472317695617676, -0.040788194195677835},
            {-2.4256153106689453, 1.8168381452560425, -0.21848803638713435}
        };
        for (int t = 0; t < 2; t++) {
            Volume v = Volumes.read(file, ReadOptions.builder().frame(t).build());
            assertArrayEquals(new int[] {3, 4, 5}, new int[] {v.nx(), v.ny(), v.nz()});
            assertEquals(VoxelType.FLOAT32, v.type());
            assertAffine(
                    new double[] {1, 2, 3, -13, 2, 3, 1, -11.5, 3, 1, 2, -11.5},
                    v.affine().orElseThrow(),
                    0);
            assertEquals(stats[t][0], v.min(), 0, "min, frame " + t);
            assertEquals(stats[t][1], v.max(), 0, "max, frame " + t);
            // the mean of 60 float32 values summed in another order: a few ulps of the sum
            assertEquals(stats[t][2], mean(v), 1e-15, "mean, frame " + t);
        }
        VolumeException past = assertThrows(
                VolumeException.class,
                () -> Volumes.read(file, ReadOptions.builder().frame(2).build()));
        assertTrue(past.getMessage().contains("--frame takes 0 to 1"), past.getMessage());
    }

    @Test
    void handWrittenFilesReadPlainAndGzipped() throws Exception {
        Volume v = SEED;
        // axes to L, S and A (rows of Mdc), spacing 0.5, 0.75, 1.25, centre (10, 20, 30)
        byte[] file = concat(
                header(4, 1, new double[] {-1, 0, 0, 0, 0, 1, 0, 1, 0}, new double[] {10, 20, 30}),
                storedBytes(v, ByteOrder.BIG_ENDIAN));
        Path mgh = dir.resolve("v.mgh"), mgz = dir.resolve("v.mgz");
        Files.write(mgh, file);
        Files.write(mgz, FormatWriters.gzip(file));
        for (Path p : new Path[] {mgh, mgz}) {
            Volume read = Volumes.read(p);
            assertEquals(v.data(), read.data(), p.toString());
            assertArrayEquals(new double[] {0.5, 0.75, 1.25}, new double[] {read.sx(), read.sy(), read.sz()});
            // column d = Mdc row d · spacing d; translation = centre − M·dims/2 = (10 + 1.75, 20 − 1.875, 30 − 1.875)
            assertAffine(
                    new double[] {-0.5, 0, 0, 11.75, 0, 0, 1.25, 18.125, 0, 0.75, 0, 28.125},
                    read.affine().orElseThrow(),
                    1e-12);
        }
    }

    /** goodRASFlag 0: nibabel's default, LSP with spacing 1 centred on 0, whatever the other fields hold (nibabel 5.5 gives this affine). */
    @Test
    void withoutGoodRasFlagTheAffineIsFreeSurfersDefault() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.UINT8, 1, 0);
        Path file = dir.resolve("v.mgh");
        Files.write(
                file,
                concat(
                        header(0, 0, new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, new double[] {5, 5, 5}),
                        storedBytes(v, ByteOrder.BIG_ENDIAN)));
        Volume read = Volumes.read(file);
        assertEquals(v.data(), read.data());
        assertEquals(1, read.sx());
        assertAffine(
                new double[] {-1, 0, 0, 3.5, 0, 0, -1, 1.5, 0, 1, 0, -2.5},
                read.affine().orElseThrow(),
                0);
    }

    @Test
    void brokenHeadersFailNamingTheField() throws Exception {
        Volume v = SEED;
        byte[] good = concat(
                header(4, 1, new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, new double[3]),
                storedBytes(v, ByteOrder.BIG_ENDIAN));
        assertFails(with(good, 0, 2), "MGH version is 2, not 1");
        assertFails(with(good, 20, 2), "MGH type 2 is not supported");
        assertFails(with(good, 16, 0), "time points (dims[3])");
        assertFails(with(good, 12, 1 << 20), "holds 210 bytes of voxels, less than");
        assertFails(java.util.Arrays.copyOf(good, 60), "shorter than the 90-byte MGH header");
    }

    private void assertFails(byte[] bytes, String expected) throws Exception {
        Path file = dir.resolve("bad.mgh");
        Files.write(file, bytes);
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(file));
        assertTrue(e.getMessage().contains(expected) && e.getMessage().contains("bad.mgh"), e.getMessage());
    }

    /** {@code bytes} with the big-endian int at {@code at} set to {@code value}. */
    private static byte[] with(byte[] bytes, int at, int value) {
        byte[] copy = bytes.clone();
        ByteBuffer.wrap(copy).putInt(at, value);
        return copy;
    }

    /** A 284-byte MGH header for NX×NY×NZ×1 voxels of {@code type}, spacing 0.5, 0.75, 1.25. */
    static byte[] header(int type, int goodRas, double[] mdc, double[] centre) {
        ByteBuffer h = ByteBuffer.allocate(284).order(ByteOrder.BIG_ENDIAN);
        h.putInt(0, 1).putInt(4, NX).putInt(8, NY).putInt(12, NZ).putInt(16, 1).putInt(20, type);
        h.putShort(28, (short) goodRas);
        double[] spacing = {0.5, 0.75, 1.25};
        for (int d = 0; d < 3; d++) {
            h.putFloat(30 + 4 * d, (float) spacing[d]);
            h.putFloat(78 + 4 * d, (float) centre[d]);
        }
        for (int n = 0; n < 9; n++) h.putFloat(42 + 4 * n, (float) mdc[n]);
        return h.array();
    }

    private static void assertAffine(double[] rows, Mat4 affine, double tolerance) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 4; c++)
                assertEquals(rows[4 * r + c], affine.get(r, c), tolerance, "affine " + r + "," + c);
        }
    }

    private static double mean(Volume v) {
        double sum = 0;
        for (long n = 0; n < v.voxelCount(); n++) sum += v.stored(n);
        return sum / v.voxelCount();
    }

    static Path resource(String name) throws URISyntaxException {
        return Path.of(MghReaderTest.class.getResource(name).toURI());
    }
}
