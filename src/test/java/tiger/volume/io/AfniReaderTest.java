package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.volume.TestVolumes.storedBytes;
import static tiger.volume.io.FormatWriters.concat;

import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Mat4;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * AFNI {@code .HEAD}/{@code .BRIK}: hand-written datasets of two sub-bricks of different types give back each
 * sub-brick's voxels and scale factor in either byte order, plain or gzipped, named by either file; the affine
 * is the one nibabel gives (IJK_TO_DICOM_REAL with x and y negated), and the one built from ORIENT_SPECIFIC,
 * ORIGIN and DELTA equals it; broken headers fail naming the attribute.
 */
class AfniReaderTest {
    private static final int NX = 7, NY = 5, NZ = 3;
    /** Sub-brick 0 (int16, no scale factor) and 1 (float32, factor 2) of {@link #write}'s datasets. */
    static final Volume BRICK0 = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);

    static final Volume BRICK1 = TestVolumes.random(NX, NY, NZ, VoxelType.FLOAT32, 1, 0);
    /** scaled+tlrc.HEAD's geometry: axes L→R, P→A, I→S, origin (66, 87, −54) and delta (−3, −3, 3) in RAI. */
    private static final String ORIENT = "1 2 4", ORIGIN = "66 87 -54", DELTA = "-3 -3 3";

    private static final String REAL = "-3 0 0 66 0 -3 0 87 0 0 3 -54";
    /** nibabel 5.5's affine for scaled+tlrc.HEAD. */
    private static final double[] NIBABEL_AFFINE = {3, 0, 0, -66, 0, 3, 0, -87, 0, 0, 3, -54};

    @TempDir
    Path dir;

    @Test
    void subBricksReadWithTheirTypesScaleAndByteOrder() throws Exception {
        for (ByteOrder order : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
            for (boolean gzip : new boolean[] {false, true}) {
                Path head = write(dir.resolve(order + "" + gzip), order, gzip, attributes(order, REAL));
                Path brik = head.resolveSibling("v+orig.BRIK" + (gzip ? ".gz" : ""));
                for (Path named : new Path[] {head, brik}) {
                    Volume first = Volumes.read(named);
                    assertEquals(BRICK0.data(), first.data(), order + " " + named);
                    assertEquals(1, first.slope());
                    Volume second =
                            Volumes.read(named, ReadOptions.builder().frame(1).build());
                    assertEquals(BRICK1.data(), second.data(), order + " " + named);
                    assertEquals(VoxelType.FLOAT32, second.type());
                    assertEquals(2, second.slope());
                    assertEquals(3, second.sx());
                    assertAffine(NIBABEL_AFFINE, second.affine().orElseThrow());
                }
            }
        }
    }

    /** Without IJK_TO_DICOM_REAL the affine comes from ORIENT_SPECIFIC, ORIGIN and DELTA: the same, exactly. */
    @Test
    void orientSpecificGivesTheSameAffine() throws Exception {
        Path head = write(dir, ByteOrder.LITTLE_ENDIAN, false, attributes(ByteOrder.LITTLE_ENDIAN, null));
        assertAffine(NIBABEL_AFFINE, Volumes.read(head).affine().orElseThrow());
        // permuted, i to I→S, j to R→L, k to P→A: RAI z = −3i + 66, x = −3j + 87, y = 3k − 54; RAS negates x and y
        String permuted = attributes(ByteOrder.LITTLE_ENDIAN, null).replace(ORIENT, "4 0 2");
        assertAffine(
                new double[] {0, 3, 0, -87, 0, 0, -3, 54, -3, 0, 0, 66},
                readWith(permuted).affine().orElseThrow());
    }

    @Test
    void brokenHeadersFailNamingTheAttribute() throws Exception {
        String good = attributes(ByteOrder.LITTLE_ENDIAN, REAL);
        assertFails(good.replace("count = 2\n 1 3", "count = 2\n 5 3"), "BRICK_TYPES holds 5");
        assertFails(good.replace("count = 5\n 7 5 3 0 0", "count = 5\n 7 5 300 0 0"), "less than");
        assertFails(good.replace("count = 3\n " + DELTA, "count = 3\n -3 x 3"), "DELTA holds 'x', not a number");
        assertFails(good.replace("count = 3\n " + DELTA, "count = 9\n " + DELTA), "DELTA has count 9 but holds");
        assertFails(good.replace("'LSB_FIRST~", "'MIDDLE~"), "BYTEORDER_STRING is 'MIDDLE'");
        assertFails(good.replace("count = 8\n 3 2", "count = 8\n 2 2"), "only 3D datasets");
        assertFails("not a header\n", "holds no AFNI attributes");
        VolumeException past = assertThrows(
                VolumeException.class,
                () -> Volumes.read(
                        write(dir.resolve("past"), ByteOrder.LITTLE_ENDIAN, false, good),
                        ReadOptions.builder().frame(2).build()));
        assertTrue(past.getMessage().contains("--frame takes 0 to 1"), past.getMessage());
        Path lone = dir.resolve("lone+orig.HEAD");
        Files.writeString(lone, good);
        VolumeException missing = assertThrows(VolumeException.class, () -> Volumes.read(lone));
        assertTrue(missing.getMessage().contains("lone+orig.BRIK (or .BRIK.gz) is missing"), missing.getMessage());
    }

    private Volume readWith(String attributes) throws Exception {
        return Volumes.read(write(Files.createTempDirectory(dir, "v"), ByteOrder.LITTLE_ENDIAN, false, attributes));
    }

    private void assertFails(String attributes, String expected) throws Exception {
        VolumeException e = assertThrows(VolumeException.class, () -> readWith(attributes));
        assertTrue(e.getMessage().contains(expected) && e.getMessage().contains("v+orig."), e.getMessage());
    }

    /** A .HEAD's text for the two sub-bricks; {@code real} the IJK_TO_DICOM_REAL values, or none. */
    static String attributes(ByteOrder order, String real) {
        StringBuilder s = new StringBuilder();
        attribute(s, "string", "TYPESTRING", "'3DIM_HEAD_ANAT~");
        attribute(s, "integer", "DATASET_RANK", "3 2 0 0 0\n 0 0 0");
        attribute(s, "integer", "DATASET_DIMENSIONS", NX + " " + NY + " " + NZ + " 0 0");
        attribute(s, "integer", "BRICK_TYPES", "1 3");
        attribute(s, "float", "BRICK_FLOAT_FACS", "0 2");
        attribute(s, "integer", "ORIENT_SPECIFIC", ORIENT);
        attribute(s, "float", "ORIGIN", ORIGIN);
        attribute(s, "float", "DELTA", DELTA);
        if (real != null) attribute(s, "float", "IJK_TO_DICOM_REAL", real);
        attribute(s, "string", "BYTEORDER_STRING", order == ByteOrder.BIG_ENDIAN ? "'MSB_FIRST~" : "'LSB_FIRST~");
        return s.toString();
    }

    private static void attribute(StringBuilder s, String type, String name, String values) {
        int count = type.equals("string") ? values.length() - 1 : values.trim().split("\\s+").length;
        s.append(String.format(
                Locale.ROOT, "\ntype = %s-attribute\nname = %s\ncount = %d\n %s\n", type, name, count, values));
    }

    /** Writes {@code v+orig.HEAD} with {@code attributes} and its BRIK of both sub-bricks into {@code folder}. */
    static Path write(Path folder, ByteOrder order, boolean gzip, String attributes) throws Exception {
        Files.createDirectories(folder);
        Path head = folder.resolve("v+orig.HEAD");
        Files.writeString(head, attributes);
        byte[] brik = concat(storedBytes(BRICK0, order), storedBytes(BRICK1, order));
        Files.write(folder.resolve("v+orig.BRIK" + (gzip ? ".gz" : "")), gzip ? FormatWriters.gzip(brik) : brik);
        return head;
    }

    private static void assertAffine(double[] rows, Mat4 affine) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 4; c++) assertEquals(rows[4 * r + c], affine.get(r, c), 0, "affine " + r + "," + c);
        }
    }
}
