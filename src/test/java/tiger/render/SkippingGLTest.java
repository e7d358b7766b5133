package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.Callable;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.tf.TransferFunctionImage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * Every skip leaves the picture as it was, and does skip. Empty-space skipping and the projections' early exit are
 * exact by construction (a zero-opacity sample adds exactly nothing; no sample can pass the data's extreme), so the
 * images must be bit-identical (maximum difference 0), and the skipping frame must say that it leapt over empty
 * space ({@link FrameAccount#emptySpaceSkipping()}) and take strictly fewer samples than the dense one.
 */
@Tag("gl")
class SkippingGLTest {
    private static final int SIZE = 160;
    /** The most leaps {@link #aLeapCrossesTheCubeOfEmptyBlocksAroundItsBlock} allows. */
    private static final long CUBE_LEAPS = 93_000;

    /** A TF whose only opaque band is narrower than any block's value range: [0.52, 0.54]. */
    static TransferFunctionImage narrowBand() {
        int w = 256;
        float[] t = new float[w * 4];
        for (int k = 0; k < w; k++) {
            float v = (k + 0.5f) / w;
            boolean in = v >= 0.52f && v <= 0.54f;
            t[4 * k] = 1;
            t[4 * k + 1] = 0.8f;
            t[4 * k + 2] = 0.3f;
            t[4 * k + 3] = in ? 0.7f : 0;
        }
        return TransferFunctionImage.fromRgba(w, 1, t);
    }

    /** Opaque from a quarter of the range up: a bright voxel's trilinear footprint and nothing else. */
    static TransferFunctionImage brightOnly() {
        int w = 64;
        float[] t = new float[w * 4];
        for (int k = 0; k < w; k++) {
            t[4 * k] = 1;
            t[4 * k + 1] = 1;
            t[4 * k + 2] = 1;
            t[4 * k + 3] = k >= w / 4 ? 1 : 0;
        }
        return TransferFunctionImage.fromRgba(w, 1, t);
    }

    /**
     * A 2D TF opaque only on the boundaries through the narrow band's values: value in [0.52, 0.54] at a gradient
     * magnitude of at least a quarter of gmax, so blocks of low gradient or of other values are empty.
     */
    static TransferFunctionImage narrowBoundaries2D() {
        int w = 128, h = 64;
        float[] t = new float[w * h * 4];
        for (int row = 0; row < h; row++) {
            for (int k = 0; k < w; k++) {
                float v = (k + 0.5f) / w, y = (row + 0.5f) / h;
                int at = 4 * (row * w + k);
                t[at] = 0.9f;
                t[at + 1] = 0.5f;
                t[at + 2] = 0.2f;
                t[at + 3] = v >= 0.52f && v <= 0.54f && y >= 0.25f ? 0.7f : 0;
            }
        }
        return TransferFunctionImage.fromRgba(w, h, t);
    }

    @Test
    void emptySpaceSkippingChangesNothing() throws Exception {
        // a single bright voxel on the corner shared by eight blocks, and one just inside a block
        Volume corner = SyntheticVolumes.brightVoxel(33, 29, 27, 8, 8, 8);
        Volume inside = SyntheticVolumes.brightVoxel(33, 29, 27, 15, 16, 23);
        Volume ml = SyntheticVolumes.marschnerLobb();
        List<Case> cases = List.of(
                new Case("bright voxel on a block corner", corner, brightOnly(), false),
                new Case("bright voxel at a block's far edge", inside, brightOnly(), false),
                new Case("narrow band, Marschner-Lobb", ml, narrowBand(), false),
                new Case("2D narrow boundaries, Marschner-Lobb", ml, narrowBoundaries2D(), true));
        for (Case c : cases) {
            for (CompositingMode mode :
                    new CompositingMode[] {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT}) {
                for (double azimuth : new double[] {30, 97}) {
                    RenderSettings.Builder b = RenderSettings.builder(SIZE, SIZE)
                            .mode(mode)
                            .camera(tiger.math.Camera.defaults().withOrbit(azimuth, 20, 2.2));
                    b = c.twoD ? b.transferFunction2D(c.tf) : b.transferFunction1D(c.tf);
                    assertSkips(c.name + " " + mode.cliName() + " az " + azimuth, c.volume, b.build());
                }
            }
        }
    }

    /**
     * A volume's blocks are as fine as their budget allows ({@link BlockGrid#edgeFor}): the skip changes nothing at
     * each edge, for a bright plane of voxels on the near face of a block and one on a block's far face (a plane,
     * since in the larger volumes a single voxel falls between the pixels' rays).
     */
    @Test
    void emptySpaceSkippingChangesNothingAtEveryBlockEdge() throws Exception {
        int[][] dims = {{33, 29, 27}, {130, 128, 128}, {258, 256, 256}};
        for (int e = 0; e < dims.length; e++) {
            int[] n = dims[e];
            int edge = BlockGrid.EDGES[e];
            assertEquals(edge, BlockGrid.edgeFor(n[0], n[1], n[2]), "the blocks of " + Arrays.toString(n));
            int far = 3 * edge - 1; // the last voxel of the third block along each axis
            for (int at : new int[] {2 * edge, far}) {
                Volume v = SyntheticVolumes.generate(n[0], n[1], n[2], (i, j, k) -> i == at ? 1 : 0);
                RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                        .transferFunction1D(brightOnly())
                        .camera(tiger.math.Camera.defaults().withOrbit(30, 20, 2.2))
                        .build();
                assertSkips("blocks of " + edge + ", bright plane x = " + at, v, s);
            }
        }
    }

    @Test
    void emptySpaceSkippingOnTheEngine() throws Exception {
        Volume engine = RealDataGLTest.engine();
        for (TransferFunctionImage tf : new TransferFunctionImage[] {narrowBand(), TestTransferFunctions.ramp1D()}) {
            RenderSettings s =
                    RenderSettings.builder(SIZE, SIZE).transferFunction1D(tf).build();
            assertSkips("engine", engine, s);
        }
    }

    /**
     * A leap crosses the whole cube of empty blocks around the ray's block ({@link Occupancy#clearance}): with two bright
     * voxels in opposite corner blocks of 16³, the occupied box is the whole grid and nearly all of it is empty. The
     * picture is the one without skipping, bit for bit, and the leaps are few: at most {@value #CUBE_LEAPS} over the
     * frame, a quarter of the 371 743 that leaping one block at a time took (measured before clearances); cubes take
     * 43 797 on Mesa.
     */
    @Test
    void aLeapCrossesTheCubeOfEmptyBlocksAroundItsBlock() throws Exception {
        Volume corners = SyntheticVolumes.generate(
                128,
                128,
                128,
                (i, j, k) -> (i == 12 && j == 12 && k == 12) || (i == 116 && j == 116 && k == 116) ? 1 : 0);
        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(brightOnly())
                .camera(tiger.math.Camera.defaults().withOrbit(30, 20, 2.2))
                .build();
        long leaps =
                assertSkips("bright voxels in opposite corners", corners, s).leaps();
        System.out.println("bright voxels in opposite corners: " + leaps + " leaps");
        assertTrue(leaps > 0 && leaps <= CUBE_LEAPS, leaps + " leaps");
    }

    /**
     * The exit stops a ray at the data's extreme, which a sample meets only on a plateau of extreme voxels: for MIP
     * the ramp's top slice, which faces the default camera; for MinIP the zero background around a bright voxel.
     * Marschner-Lobb (extremes at points only) checks that the exit changes nothing where it rarely fires.
     */
    @Test
    void projectionEarlyExitChangesNothing() throws Exception {
        Volume corner = SyntheticVolumes.brightVoxel(33, 29, 27, 16, 8, 8);
        Volume rampTowardsTheEye = SyntheticVolumes.ramp(33, 29, 27, 2);
        for (CompositingMode mode : new CompositingMode[] {CompositingMode.MIP, CompositingMode.MINIP}) {
            Volume plateau = mode == CompositingMode.MIP ? rampTowardsTheEye : corner;
            for (Volume v : new Volume[] {plateau, SyntheticVolumes.marschnerLobb()}) {
                RenderSettings s = RenderSettings.builder(SIZE, SIZE).mode(mode).build();
                String label = mode.cliName() + " early exit" + (v == plateau ? " on a plateau" : ", Marschner-Lobb");
                long[] samples =
                        render(v, s, s.toBuilder().projectionEarlyExit(false).build(), label).samples;
                if (v == plateau) {
                    assertTrue(
                            samples[0] < samples[1],
                            label + ": the exit takes fewer samples, " + samples[0] + " vs " + samples[1]);
                }
            }
        }
    }

    /**
     * MIP and MinIP leap over blocks whose value range cannot raise the maximum (lower the minimum) found so far: the
     * image is the one without leaps bit for bit, with and without a TF, from the default camera and the opposite one.
     * A leap never adds a sample; over the two cameras each scene takes strictly fewer. Leaps pay only once a ray has
     * met a large (small) value: Marschner-Lobb's waves are brightest at z = -1 and darkest at z = +1, so MIP saves
     * nothing from the default camera (on the +z side: rays meet the dark end first) and MinIP nothing from below.
     */
    @Test
    void projectionLeapsChangeNothing() throws Exception {
        // CThead last: where the shared datasets are missing, the others have run
        List<Callable<Volume>> volumes =
                List.of(RealDataGLTest::engine, SyntheticVolumes::marschnerLobb, RealDataGLTest::cthead);
        tiger.math.Camera[] cameras = {
            tiger.math.Camera.defaults(), tiger.math.Camera.defaults().withOrbit(210, -20, 3)
        };
        for (Callable<Volume> load : volumes) {
            Volume v = load.call();
            for (CompositingMode mode : new CompositingMode[] {CompositingMode.MIP, CompositingMode.MINIP}) {
                for (TransferFunctionImage tf : new TransferFunctionImage[] {null, TestTransferFunctions.ramp1D()}) {
                    long[] total = {0, 0};
                    String scene = v + " " + mode.cliName() + (tf == null ? "" : " with a TF");
                    for (tiger.math.Camera camera : cameras) {
                        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                                .mode(mode)
                                .transferFunction1D(tf)
                                .camera(camera)
                                .build();
                        String label = scene + ", azimuth " + camera.azimuth();
                        Rendered r =
                                render(v, s, s.toBuilder().skipEmptySpace(false).build(), label);
                        System.out.printf(
                                "%s: samples per ray %.2f with leaps, %.2f without (%.2fx fewer)%n",
                                label,
                                (double) r.samples[0] / (SIZE * SIZE),
                                (double) r.samples[1] / (SIZE * SIZE),
                                (double) r.samples[1] / r.samples[0]);
                        assertTrue(r.with.emptySpaceSkipping(), label + ": leaps engaged");
                        assertTrue(r.samples[0] <= r.samples[1], label + ": a leap adds no sample");
                        total[0] += r.samples[0];
                        total[1] += r.samples[1];
                    }
                    assertTrue(
                            total[0] < total[1], scene + ": leaps take fewer samples, " + total[0] + " vs " + total[1]);
                }
            }
        }
    }

    /**
     * Renders with and without empty-space skipping: the same image, skipping engaged, strictly fewer samples. MIP's
     * and MinIP's leaps, off by default where they do not pay, are turned on. Returns what it rendered.
     */
    private static Rendered assertSkips(String label, Volume v, RenderSettings s) throws Exception {
        Rendered r = render(v, s, s.toBuilder().skipEmptySpace(false).build(), label);
        assertTrue(
                r.with.emptySpaceSkipping(), label + ": skipping engaged (occupied " + r.with.occupiedFraction() + ")");
        assertTrue(
                r.samples[0] < r.samples[1],
                label + ": skipping takes fewer samples, " + r.samples[0] + " vs " + r.samples[1]);
        return r;
    }

    /** The sample counts {with, without}, the leaps of the frame with the skip, and what that frame did. */
    private record Rendered(long[] samples, long leaps, FrameAccount with) {}

    private static Rendered render(Volume v, RenderSettings with, RenderSettings without, String label)
            throws Exception {
        return WithRenderer.call(v, (gl, renderer) -> {
            renderer.countRays(true);
            renderer.useProjectionLeaps(true);
            FrameAccount account = renderer.render(gl, with);
            BufferedImage a = renderer.image(gl);
            RayStatistics withSkip = renderer.statistics(gl);
            long sa = withSkip.samples();
            renderer.render(gl, without);
            BufferedImage b = renderer.image(gl);
            long sb = renderer.statistics(gl).samples();
            ImageDifference d = ImageDifference.of(a, b);
            System.out.println(label + ": " + d + ", samples " + sa + " with the skip, " + sb + " without");
            assertEquals(0, d.max(), label + ": bit-identical, " + d);
            if (with.mode() != CompositingMode.MINIP) {
                assertTrue(VolumeRendererGLTest.nonBlank(b), label + ": the scene is not empty");
            }
            return new Rendered(new long[] {sa, sb}, withSkip.leaps(), account);
        });
    }

    @Test
    void tfEditUploadsOnceAndAnUnchangedFrameRunsNothing() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        GLTestContext.get().run(gl -> {
            VolumeTexture texture = new VolumeTexture(ml);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                RenderSettings s = RenderSettings.builder(64, 64)
                        .transferFunction1D(TestTransferFunctions.ramp1D())
                        .build();
                FrameAccount first = renderer.render(gl, s);
                assertEquals(1, first.passesRun());
                assertEquals(1, first.tfUploads());
                assertEquals(1, first.occupancyUpdates());
                FrameAccount unchanged = renderer.render(gl, s);
                assertEquals(0, unchanged.passesRun(), "an unchanged frame renders nothing");
                assertEquals(0, unchanged.tfUploads());
                assertEquals(0, unchanged.occupancyUpdates());
                FrameAccount edited = renderer.render(
                        gl, s.toBuilder().transferFunction1D(narrowBand()).build());
                assertEquals(1, edited.tfUploads(), "a TF edit uploads the TF once");
                assertEquals(1, edited.occupancyUpdates(), "and recomputes occupancy once");
                assertEquals(List.of("raycast ftb"), edited.passes().ran());
                FrameAccount moved = renderer.render(
                        gl,
                        s.toBuilder()
                                .transferFunction1D(narrowBand())
                                .camera(tiger.math.Camera.defaults().withOrbit(40, 20, 3))
                                .build());
                assertEquals(1, moved.passesRun(), "a camera move renders again");
                assertEquals(0, moved.tfUploads());
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
            return null;
        });
    }

    private record Case(String name, Volume volume, TransferFunctionImage tf, boolean twoD) {}
}
