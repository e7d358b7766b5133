package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Mat4;
import tiger.volume.PatientOrientation;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * The index-to-RAS+ affine the readers attach (docs/rendering.md section 7), against the matrix worked out by hand
 * from the header, with its orientation code: NIfTI's sform over its qform, the qform's quaternion and qfac,
 * DICOM's orientation and sorted positions (LPS negated to RAS), NRRD's space directions and origin, MetaImage's
 * TransformMatrix and Offset (LPS); and none for a file that places nothing.
 */
class PatientAffineTest {
    private static final Volume SEED = TestVolumes.random(4, 3, 2, VoxelType.INT16, 1, 0);

    @TempDir
    Path dir;

    @Test
    void niftiSformWinsOverQform() throws Exception {
        Path file = nifti(h -> {
            h.putShort(252, (short) 1).putShort(254, (short) 2); // qform and sform codes both set
            float[] srow = {0, 0, -2, 10, -1, 0, 0, 20, 0, 3, 0, 30};
            for (int n = 0; n < 12; n++) h.putFloat(280 + 4 * n, srow[n]);
        });
        Mat4 m = Volumes.read(file).affine().orElseThrow();
        assertRows(m, 0, 0, -2, 10, -1, 0, 0, 20, 0, 3, 0, 30);
        assertEquals("PSL", PatientOrientation.code(m));
    }

    @Test
    void niftiQformIsTheQuaternionTimesPixdim() throws Exception {
        // b, c, d = 0, 0, 1: a half turn about z, so i runs left and j posterior; qfac -1 sends k inferior
        Path file = nifti(h -> {
            h.putShort(252, (short) 1)
                    .putFloat(264, 1)
                    .putFloat(268, 5)
                    .putFloat(272, 6)
                    .putFloat(276, 7);
            h.putFloat(76, -1);
        });
        Mat4 m = Volumes.read(file).affine().orElseThrow();
        assertRows(m, -SEED.sx(), 0, 0, 5, 0, -SEED.sy(), 0, 6, 0, 0, -SEED.sz(), 7);
        assertEquals("LPI", PatientOrientation.code(m));
    }

    @Test
    void niftiWithoutCodesAndRawDataHaveNoAffine() throws Exception {
        assertTrue(Volumes.read(nifti(h -> {})).affine().isEmpty());
        Path raw = dir.resolve("v.raw");
        FormatWriters.raw(SEED, raw, ByteOrder.LITTLE_ENDIAN, false);
        assertTrue(Volumes.read(
                        raw,
                        ReadOptions.builder()
                                .raw(4, 3, 2, VoxelType.INT16, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                                .build())
                .affine()
                .isEmpty());
    }

    @Test
    void dicomPlacesTheSortedSlicesInRas() throws Exception {
        // DicomWriter: rows along +x, columns (0, cos 30°, sin 30°), slice k at (-3, -sin·d, cos·d), d = 7 + k·sz (LPS)
        DicomWriter.series(SEED, dir, DicomWriter.Syntax.EXPLICIT_LITTLE);
        Mat4 m = Volumes.read(dir).affine().orElseThrow();
        double c = DicomWriter.COS, s = DicomWriter.SIN, sx = SEED.sx(), sy = SEED.sy(), sz = SEED.sz();
        assertRows(m, -sx, 0, 0, 3, 0, -c * sy, s * sz, s * 7, 0, s * sy, c * sz, c * 7);
        assertEquals("oblique", PatientOrientation.code(m));
    }

    @Test
    void nrrdSpaceDirectionsAndOriginInLps() throws Exception {
        Path file = dir.resolve("v.nhdr");
        FormatWriters.raw(SEED, dir.resolve("v.raw"), ByteOrder.LITTLE_ENDIAN, false);
        Files.writeString(
                file,
                "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nspace: left-posterior-superior\n"
                        + "space directions: (0.5,0,0) (0,0,-0.75) (0,1.25,0)\nspace origin: (1,2,3)\nendian: little\n"
                        + "encoding: raw\ndata file: v.raw\n");
        Mat4 m = Volumes.read(file).affine().orElseThrow();
        assertRows(m, -0.5, 0, 0, -1, 0, 0, -1.25, -2, 0, -0.75, 0, 3);
        assertEquals("LIP", PatientOrientation.code(m));
    }

    @Test
    void metaImageTransformMatrixColumnsAndOffsetInLps() throws Exception {
        // ITK's reading: each three numbers one axis' direction; i runs +y (posterior), j runs -x (right) in LPS
        Mat4 m = Volumes.read(metaImage("TransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 1 2 3\n"))
                .affine()
                .orElseThrow();
        double sx = SEED.sx(), sy = SEED.sy(), sz = SEED.sz();
        assertRows(m, 0, sy, 0, -1, -sx, 0, 0, -2, 0, 0, sz, 3);
        assertEquals("PRS", PatientOrientation.code(m));
        // the aliases, and ITK's default axes when only an origin is given
        Mat4 origin = Volumes.read(metaImage("Origin = 4 5 6\n")).affine().orElseThrow();
        assertRows(origin, -sx, 0, 0, -4, 0, -sy, 0, -5, 0, 0, sz, 6);
        assertEquals("LPS", PatientOrientation.code(origin));
        assertTrue(Volumes.read(metaImage("")).affine().isEmpty(), "no matrix, no offset: no affine");
    }

    /** A MetaImage of SEED whose header has {@code placement} lines before its data file. */
    private Path metaImage(String placement) throws Exception {
        Path header = dir.resolve("v" + System.nanoTime() + ".mhd");
        FormatWriters.metaImage(SEED, header, ByteOrder.LITTLE_ENDIAN, false, false);
        String text = Files.readString(header);
        Files.writeString(header, text.replace("ElementDataFile", placement + "ElementDataFile"));
        return header;
    }

    private Path nifti(java.util.function.Consumer<ByteBuffer> patch) throws Exception {
        Path file = dir.resolve("v" + System.nanoTime() + ".nii");
        FormatWriters.nifti(SEED, file, ByteOrder.LITTLE_ENDIAN, false);
        byte[] bytes = Files.readAllBytes(file);
        patch.accept(ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN));
        Files.write(file, bytes);
        return file;
    }

    /** The affine's top three rows, to float precision (NIfTI-1 stores floats). */
    private static void assertRows(Mat4 m, double... rows) {
        for (int n = 0; n < 12; n++)
            assertEquals(rows[n], m.get(n / 4, n % 4), 1e-6, "row " + n / 4 + " column " + n % 4);
        assertEquals(1, m.get(3, 3));
    }
}
