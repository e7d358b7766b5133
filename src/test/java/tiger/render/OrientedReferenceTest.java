package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Rgb;
import tiger.math.Vec3;
import tiger.volume.OrientedAnatomy;
import tiger.volume.Volume;

/**
 * The CPU reference places a volume that has an affine where it is in the patient (docs/rendering.md section 7): the
 * same anatomy stored with its axes reversed or permuted, its affine updated to match, renders the same image, and a
 * voxel lands on the screen where its patient position says.
 */
class OrientedReferenceTest {
    private static final int SIZE = 64;
    /**
     * Reordered storage moves every sample's index computation through a different matrix, which changes its value
     * by float64 rounding (about 1e-15); a sample count {@code ceil(L/Δ)} flipped by that rounding would move a pixel
     * by a step's worth (about 1e-3), so any bound between the two tells them apart.
     */
    private static final double SAME = 1e-9;

    @Test
    void reversedAndPermutedStorageRendersTheSameImage() {
        for (Mat4 affine : new Mat4[] {OrientedAnatomy.oblique(), OrientedAnatomy.sheared()}) {
            Volume base = OrientedAnatomy.anatomy().withAffine(affine);
            Volume[] variants = {
                OrientedAnatomy.reordered(base, new int[] {0, 1, 2}, new boolean[] {true, false, false}),
                OrientedAnatomy.reordered(base, new int[] {2, 0, 1}, new boolean[] {false, true, false}),
                OrientedAnatomy.reordered(base, new int[] {1, 2, 0}, new boolean[] {true, true, true})
            };
            for (Map.Entry<String, RenderSettings> c :
                    OrientedScenes.cases(SIZE).entrySet()) {
                ReferenceResult expected = new ReferenceRenderer(base).render(c.getValue());
                assertTrue(
                        drawn(expected) > SIZE * SIZE / 50,
                        c.getKey() + ": the anatomy covers too little of the image to test anything");
                for (Volume v : variants) {
                    double d = largestDifference(expected, new ReferenceRenderer(v).render(c.getValue()));
                    assertTrue(d <= SAME, c.getKey() + ", " + v + ": differs by " + d);
                }
                // the reversed storage placed by the first affine is the mirror image: the comparison can fail
                Volume misplaced = variants[0].withAffine(affine);
                assertTrue(
                        largestDifference(expected, new ReferenceRenderer(misplaced).render(c.getValue())) > 0.05,
                        c.getKey() + ": the mirrored anatomy renders like the right one");
            }
        }
    }

    @Test
    void aVoxelLandsWhereItsPatientPositionSays() {
        // the anatomy's brightest voxel, (3, 3, 2), seen in MIP from the front (azimuth 0) and the patient's left (90)
        Mat4 ras = Mat4.ofRows(2, 0, 0, -10, 0, 2, 0, 5, 0, 0, 2, 7, 0, 0, 0, 1);
        Volume upright = OrientedAnatomy.anatomy().withAffine(ras);
        Map<Volume, Mat4> placed = Map.of(
                upright,
                ras,
                OrientedAnatomy.reordered(upright, new int[] {0, 1, 2}, new boolean[] {true, true, true}),
                ras,
                OrientedAnatomy.anatomy().withAffine(OrientedAnatomy.oblique()),
                OrientedAnatomy.oblique());
        for (Map.Entry<Volume, Mat4> p : placed.entrySet()) {
            for (double azimuth : new double[] {0, 90}) {
                Camera camera = Camera.defaults().withOrbit(azimuth, 0, 3).withOrthographic(1.2);
                ReferenceResult image = new ReferenceRenderer(p.getKey())
                        .render(RenderSettings.builder(SIZE, SIZE)
                                .camera(camera)
                                .mode(CompositingMode.MIP)
                                .build());
                int brightest = 0;
                for (int n = 1; n < SIZE * SIZE; n++) {
                    if (grey(image, n) > grey(image, brightest)) brightest = n;
                }
                Vec3 world = display(p.getValue(), 3, 3, 2);
                // orthographic: NDC x = x·right/(h/2), y = x·up/(h/2); pixel centres at (c + ½)/W·2 − 1, rows from the
                // top
                double column = (world.dot(camera.right()) / 0.6 + 1) / 2 * SIZE - 0.5;
                double row = (1 - world.dot(camera.up()) / 0.6) / 2 * SIZE - 0.5;
                String what = p.getKey().affine().orElseThrow() + " from azimuth " + azimuth;
                // the peak sits at a voxel centre; the rays nearest it see the MIP's largest value
                assertEquals(column, brightest % SIZE, 1.0, "column, " + what);
                assertEquals(row, brightest / SIZE, 1.0, "row, " + what);
            }
        }
        // by hand for the upright volume: the voxel is 3.5, 2 and 2 voxels (of 2 mm) right, posterior and inferior of
        // the centre of a box whose largest side is 28 mm, so at (7, −4, −4)/28 in (L, S, A): the screen's right from
        // the front would be the patient's right, which is wrong; x_D = −x_RAS puts it on the left
        assertEquals(
                0,
                new Vec3(7, -4, -4).times(1 / 28.0).minus(display(ras, 3, 3, 2)).length(),
                1e-12);
    }

    /**
     * The world point of the anatomy's voxel (i, j, k) placed by {@code affine}: its RAS+ position less the box
     * centre's, scaled by 1/max(n_i |m_i|), in the display frame (L, S, A) of section 7.
     */
    private static Vec3 display(Mat4 affine, int i, int j, int k) {
        Volume anatomy = OrientedAnatomy.anatomy();
        int[] n = {anatomy.nx(), anatomy.ny(), anatomy.nz()};
        Vec3 centre = affine.transformPoint(new Vec3((n[0] - 1) / 2.0, (n[1] - 1) / 2.0, (n[2] - 1) / 2.0));
        double extent = 0;
        for (int a = 0; a < 3; a++) {
            extent = Math.max(extent, n[a] * new Vec3(affine.get(0, a), affine.get(1, a), affine.get(2, a)).length());
        }
        Vec3 r = affine.transformPoint(new Vec3(i, j, k)).minus(centre).times(1 / extent);
        return new Vec3(-r.x(), r.z(), r.y());
    }

    @Test
    void avg152FromTheFrontShowsThePatientsLeftOnTheScreensRight() throws Exception {
        // avg152T1 is RAS with 2 mm voxels; white marks run through every axial slice: an
        // "L" over voxels i = 11..36 (x_RAS = −68..−18 mm, the patient's left) and an "R" over i = 48..71
        Volume avg = OrientedScenes.avg152();
        assertEquals("RAS", tiger.volume.PatientOrientation.code(avg.affine().orElseThrow()));
        int w = 182, h = 128;
        Camera front = Camera.defaults().withOrbit(0, 0, 3).withOrthographic(1.2);
        ReferenceResult image = new ReferenceRenderer(avg)
                .render(RenderSettings.builder(w, h)
                        .camera(front)
                        .mode(CompositingMode.MIP)
                        .build());
        // the marks are the only voxels above 250: in MIP, the columns they cover are white, the others darker; a
        // mirrored image would show the R where the L belongs and the L in the dark gap right of the R
        double scale = 1 / 218.0; // the largest extent, 109 voxels of 2 mm along j; the middle voxel's x_RAS is 0
        int marked = 0;
        for (int column = 0; column < w; column++) {
            double xD = ((column + 0.5) / w * 2 - 1) * 0.6 * w / h; // NDC x times the view's half-width
            double xRas = -xD / scale;
            // one voxel of margin for the trilinear edges of the marks
            boolean inL = xRas > -66 && xRas < -20, inR = xRas > 8 && xRas < 50;
            boolean outside = xRas < -72 || (xRas > -14 && xRas < 2) || xRas > 56;
            double grey = image.pixel(column, h / 2).r();
            if (inL || inR) {
                assertTrue(grey > 0.99, "column " + column + " (x_RAS " + xRas + " mm) should show a mark: " + grey);
                marked++;
            }
            if (outside) assertTrue(grey < 0.98, "column " + column + " (x_RAS " + xRas + " mm) shows a mark");
        }
        assertTrue(marked > 40, marked + " columns checked for marks");
    }

    private static double grey(ReferenceResult image, int n) {
        return image.pixel(n % SIZE, n / SIZE).r();
    }

    private static int drawn(ReferenceResult image) {
        int n = 0;
        for (int py = 0; py < image.height(); py++) {
            for (int px = 0; px < image.width(); px++) if (image.alpha(px, py) > 0.01) n++;
        }
        return n;
    }

    private static double largestDifference(ReferenceResult a, ReferenceResult b) {
        double d = 0;
        for (int py = 0; py < a.height(); py++) {
            for (int px = 0; px < a.width(); px++) {
                Rgb p = a.pixel(px, py), q = b.pixel(px, py);
                d = Math.max(
                        d,
                        Math.max(Math.abs(p.r() - q.r()), Math.max(Math.abs(p.g() - q.g()), Math.abs(p.b() - q.b()))));
            }
        }
        return d;
    }
}
