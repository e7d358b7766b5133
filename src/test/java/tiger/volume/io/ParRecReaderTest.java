package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Philips PAR/REC: a hand-written pair of two dynamics of three slices, listed out of slice order and stored in
 * the REC in yet another, each slice with its own rescale slope and intercept, reads as {@code PV·RS + RI} per
 * slice in slice order (the float32 nearest the exact value), with nibabel's spacing; broken pairs fail naming
 * the file and what is wrong.
 */
class ParRecReaderTest {
    private static final int NX = 4, NY = 3, SLICES = 3, DYNAMICS = 2;
    /** Slice k of dynamic d: its place in the REC, rescale intercept and slope. */
    private static final int[][] REC_INDEX = {{4, 0, 2}, {1, 5, 3}};

    @TempDir
    Path dir;

    @Test
    void slicesReadScaledInSliceOrderPerDynamic() throws Exception {
        Path par = write(dir, imageLines(1));
        for (Path named : new Path[] {par, dir.resolve("v.REC")}) {
            for (int d = 0; d < DYNAMICS; d++) {
                Volume v = Volumes.read(named, ReadOptions.builder().frame(d).build());
                assertEquals(VoxelType.FLOAT32, v.type());
                assertEquals(3.75, v.sx());
                assertEquals(2.5, v.sy());
                assertEquals(6 + 2, v.sz(), 0, "slice thickness + gap");
                for (int k = 0; k < SLICES; k++) {
                    for (int j = 0; j < NY; j++) {
                        for (int i = 0; i < NX; i++) {
                            double expected = stored(REC_INDEX[d][k], i, j) * slope(d, k) + intercept(d, k);
                            assertEquals(
                                    (float) expected,
                                    v.value(i, j, k),
                                    0,
                                    "d" + d + " (" + i + "," + j + "," + k + ")");
                        }
                    }
                }
            }
        }
        VolumeException past = assertThrows(
                VolumeException.class,
                () -> Volumes.read(par, ReadOptions.builder().frame(2).build()));
        assertTrue(past.getMessage().contains("--frame takes 0 to 1"), past.getMessage());
    }

    @Test
    void brokenPairsFailNamingWhatIsWrong() throws Exception {
        String good = imageLines(1);
        assertFails(
                good + good.lines().findFirst().orElseThrow().replaceFirst("^(\\s*\\d+\\s+)1", "$12") + "\n", "echoes");
        assertFails(good.replaceFirst(" 16 ", " 12 "), "differ in column 8");
        // dynamic 2's slice 3 relabelled slice 1: two images of one slice, as diffusion series have
        assertFails(good.replaceFirst("^  3 ", "  1 "), "several images of one slice");
        assertFails(good.replaceFirst("3\\.750", "x"), "not a number");
        assertFails(good + "1 2 3\n", "fewer than the 30");
        assertFails(good.replaceFirst("\\s+4\\s+16", " 40 16"), "too few for image 40");
        assertFails("# only comments\n", "holds no image lines");
        Path truncated = write(Files.createTempDirectory(dir, "truncated"), good);
        Files.writeString(truncated, Files.readString(truncated).replace("dynamics : 2", "dynamics : 4"));
        VolumeException short4 = assertThrows(VolumeException.class, () -> Volumes.read(truncated));
        assertTrue(short4.getMessage().contains("holds 4 dynamics but lists images of 2"), short4.getMessage());
        Path lone = dir.resolve("lone.PAR");
        Files.writeString(lone, good);
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(lone));
        assertTrue(e.getMessage().contains("lone.REC is missing"), e.getMessage());
    }

    private void assertFails(String lines, String expected) throws Exception {
        Path par = write(Files.createTempDirectory(dir, "bad"), lines);
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(par));
        assertTrue(e.getMessage().contains(expected) && e.getMessage().contains("v."), e.getMessage());
    }

    private static double slope(int d, int k) {
        return 0.25 + 0.5 * k + d;
    }

    private static double intercept(int d, int k) {
        return -1.5 * k + 0.125 * d;
    }

    /** The stored value of pixel (i, j) of REC image {@code index}. */
    private static int stored(int index, int i, int j) {
        return 1000 * index + 37 * j + i + 60000 * (index % 2);
    }

    /** The PAR's image lines (version 4.2 columns), dynamic 1's last slice first; {@code echo} in every line. */
    static String imageLines(int echo) {
        StringBuilder s = new StringBuilder();
        for (int d = DYNAMICS - 1; d >= 0; d--) {
            for (int k = SLICES - 1; k >= 0; k--) {
                s.append(String.format(
                        Locale.ROOT,
                        "  %d %d %d 1 0 2 %d 16 100 %d %d %.4f %.4f 1.0e-3 1000 2000 0 0 0 0 0 0 6.000 2.000 0 1 0 2 3.750 2.500 30.0 0.0 0.0\n",
                        k + 1,
                        echo,
                        d + 1,
                        REC_INDEX[d][k],
                        NX,
                        NY,
                        intercept(d, k),
                        slope(d, k)));
            }
        }
        return s.toString();
    }

    /** Writes {@code v.PAR} (a comment header and {@code lines}) and {@code v.REC} of six 16-bit images into {@code folder}. */
    static Path write(Path folder, String lines) throws Exception {
        Path par = folder.resolve("v.PAR");
        Files.writeString(
                par,
                "# === DATA DESCRIPTION FILE ===\n.    Max. number of dynamics : 2\n# === IMAGE INFORMATION ===\n\n"
                        + lines);
        ByteBuffer rec = ByteBuffer.allocate(DYNAMICS * SLICES * NX * NY * 2).order(ByteOrder.LITTLE_ENDIAN);
        for (int index = 0; index < DYNAMICS * SLICES; index++) {
            for (int j = 0; j < NY; j++) {
                for (int i = 0; i < NX; i++) rec.putShort((short) stored(index, i, j));
            }
        }
        Files.write(folder.resolve("v.REC"), rec.array());
        return par;
    }
}
