package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Rgb;
import tiger.render.CompositingMode;
import tiger.render.ReferenceRenderer;
import tiger.render.ReferenceResult;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.tf.TransferFunctionImage;
import tiger.volume.OrientedAnatomy;
import tiger.volume.Volume;

/**
 * The same anatomy written to files stored another way, read back and rendered by the CPU reference, gives the same
 * image as the anatomy itself (docs/rendering.md section 7): NIfTI files whose voxel axes are reversed or permuted
 * with the sform to match, and DICOM series of one oblique anatomy written head first and feet first, and with the
 * rows of every slice reversed (so that the slices' normal, along which the reader sorts them, turns round). The
 * bound, 1e-9 on each channel before quantization, is float64 rounding through different index matrices; a sample
 * count that such rounding flipped would move a pixel by about 1e-3, and a mirrored anatomy by far more.
 */
class OrientedFilesRenderTest {
    private static final double SAME = 1e-9;
    private static final RenderSettings SHADED = RenderSettings.builder(48, 48)
            .camera(Camera.defaults().withOrbit(35, 25, 2.6))
            .transferFunction1D(ramp())
            .shading(Shading.DEFAULT)
            .build();
    private static final RenderSettings MIP = RenderSettings.builder(48, 48)
            .camera(Camera.defaults().withOrbit(-60, 10, 2.6))
            .mode(CompositingMode.MIP)
            .build();

    @TempDir
    Path dir;

    @Test
    void niftiStoredReversedOrPermutedRendersTheSame() throws Exception {
        Volume anatomy = OrientedAnatomy.anatomy().withAffine(OrientedAnatomy.oblique());
        List<Volume> stored = List.of(
                anatomy,
                OrientedAnatomy.reordered(anatomy, new int[] {0, 1, 2}, new boolean[] {true, false, true}),
                OrientedAnatomy.reordered(anatomy, new int[] {2, 0, 1}, new boolean[] {false, true, false}));
        for (Volume v : stored) {
            Path file = dir.resolve("v" + System.nanoTime() + ".nii");
            FormatWriters.nifti(v, file, ByteOrder.LITTLE_ENDIAN, false);
            Volume read = Volumes.read(file);
            assertLinearPartsEqual(v.affine().orElseThrow(), read.affine().orElseThrow());
            assertRendersAs(anatomy, read, file.toString());
        }
    }

    @Test
    void dicomSeriesInEitherSliceOrderRendersTheSame() throws Exception {
        Volume anatomy = OrientedAnatomy.anatomy().withAffine(OrientedAnatomy.oblique());
        // rows reversed: j runs the other way, so the normal i × j turns round and the reader stacks k backwards
        Volume upsideDown = OrientedAnatomy.reordered(anatomy, new int[] {0, 1, 2}, new boolean[] {false, true, false});
        int n = 0;
        for (Volume v : List.of(anatomy, upsideDown)) {
            for (boolean feetFirst : new boolean[] {false, true}) {
                Path folder = Files.createDirectory(dir.resolve("series" + n++));
                DicomWriter.placedSeries(v, folder, feetFirst);
                Volume read = Volumes.read(folder);
                assertEquals(
                        v == anatomy ? 1 : -1,
                        Math.signum(read.affine().orElseThrow().get(2, 2))
                                * Math.signum(anatomy.affine().orElseThrow().get(2, 2)),
                        "the reader's k runs " + folder);
                assertRendersAs(anatomy, read, folder + (feetFirst ? " feet first" : " head first"));
            }
        }
    }

    private static void assertRendersAs(Volume expected, Volume actual, String what) {
        for (RenderSettings s : List.of(SHADED, MIP)) {
            ReferenceResult a = new ReferenceRenderer(expected).render(s), b = new ReferenceRenderer(actual).render(s);
            double d = 0;
            int drawn = 0;
            for (int py = 0; py < s.height(); py++) {
                for (int px = 0; px < s.width(); px++) {
                    Rgb p = a.pixel(px, py), q = b.pixel(px, py);
                    d = Math.max(d, Math.abs(p.r() - q.r()) + Math.abs(p.g() - q.g()) + Math.abs(p.b() - q.b()));
                    if (p.r() + p.g() + p.b() > 0.05) drawn++;
                }
            }
            assertTrue(drawn > s.width() * s.height() / 20, what + ": too little drawn to compare (" + drawn + ")");
            assertTrue(d <= SAME, what + ", " + s.mode() + ": differs by " + d);
        }
    }

    /** The linear parts agree to float precision (NIfTI stores floats); the translation only moves a centred box. */
    private static void assertLinearPartsEqual(Mat4 expected, Mat4 actual) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) assertEquals(expected.get(r, c), actual.get(r, c), 1e-6, r + "," + c);
        }
    }

    private static TransferFunctionImage ramp() {
        float[] rgba = new float[64 * 4];
        for (int x = 0; x < 64; x++) {
            float v = (x + 0.5f) / 64;
            rgba[4 * x] = v;
            rgba[4 * x + 1] = 1 - v;
            rgba[4 * x + 2] = 0.5f;
            rgba[4 * x + 3] = v < 0.2f ? 0 : 0.5f * (v - 0.2f);
        }
        return TransferFunctionImage.fromRgba(64, 1, rgba);
    }
}
