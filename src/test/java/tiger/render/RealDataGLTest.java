package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.image.BufferedImage;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.core.TextureFormat;
import tiger.math.Camera;
import tiger.tf.PiecewiseLinearLookup;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.BundledDatasets;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * The GPU ray caster on real data against the CPU reference, and the properties the contract promises: ftb
 * without early termination equals btf, early termination changes little while saving samples, opacity
 * correction converges with the step, and the box has the volume's physical shape. Datasets: CThead (Stanford,
 * 16-bit, spacing 1:1:2) and the engine (volvis.org, General Electric), from ../shared/datasets.
 * Tolerances as in VolumeRendererGLTest: RMSE 0.5/255 over all pixels and max 3/255 over all but the rays whose
 * sample count float32 cannot decide ({@link IllConditionedRays}, fewer than one in 1000).
 */
@Tag("gl")
class RealDataGLTest {
    private static final Path DATA = Path.of(System.getProperty("tiger.shared", "../shared"), "datasets");
    private static final int SIZE = 256;

    static Volume cthead() throws VolumeException {
        Path dir = DATA.resolve("cthead/slices");
        assumeTrue(Files.isDirectory(dir), "shared dataset missing: " + dir);
        return Volumes.read(
                dir.resolve("CThead.%d"),
                ReadOptions.builder()
                        .raw(256, 256, 0, VoxelType.UINT16, ByteOrder.BIG_ENDIAN, 1, 1, 2)
                        .slices(1, 113)
                        .build());
    }

    /** The engine CT the repository bundles: no skip in a bare clone. */
    static Volume engine() throws VolumeException {
        return BundledDatasets.engine();
    }

    /** A dataset read when its turn comes: the bundled engine's cases run even where CThead then skips. */
    private interface Dataset {
        Volume load() throws VolumeException;
    }

    private static final Dataset[] ENGINE_THEN_CTHEAD = {RealDataGLTest::engine, RealDataGLTest::cthead};

    @Test
    void everySchemeMatchesTheReferenceOnCtheadAndTheEngine() throws Exception {
        for (Dataset dataset : ENGINE_THEN_CTHEAD) {
            Volume v = dataset.load();
            ReferenceRenderer reference = new ReferenceRenderer(v);
            for (CompositingMode mode : CompositingMode.values()) {
                TransferFunctionImage[] tfs = mode.isProjection()
                        ? new TransferFunctionImage[] {null, TestTransferFunctions.ramp1D()}
                        : new TransferFunctionImage[] {
                            TestTransferFunctions.ramp1D(), TestTransferFunctions.boundaries2D()
                        };
                for (int t = 0; t < tfs.length; t++) {
                    RenderSettings.Builder b = RenderSettings.builder(SIZE, SIZE)
                            .mode(mode)
                            .isoSurfaces(TestTransferFunctions.isoSurfaces());
                    RenderSettings s = (t == 1 && !mode.isProjection()
                                    ? b.transferFunction2D(tfs[t])
                                    : b.transferFunction1D(tfs[t]))
                            .build();
                    boolean[] ill = IllConditionedRays.mask(v, s);
                    String label = v + " " + mode.cliName()
                            + (t == 0
                                    ? (mode.isProjection() ? " grey" : " 1D")
                                    : (mode.isProjection() ? " 1D" : " 2D"));
                    ImageDifference d = ImageEvidence.assertMatchesReference(
                            label, gpu(v, s), reference.render(s).toImage(), ill);
                    System.out.println(label + ": " + d + " (max over all but " + IllConditionedRays.count(ill)
                            + " ill-conditioned rays)");
                    assertTrue(IllConditionedRays.count(ill) < ill.length / 1000, "ill-conditioned rays are rare");
                }
            }
        }
    }

    /**
     * Each way a scene can reach the GPU matches the reference alike: voxels as R32F or R16 texels, and a 1D TF
     * evaluated as its few linear pieces (the dark ramp to white: three) or fetched from its texture (a curve), in
     * both compositing orders.
     */
    @Test
    void everyEncodingAndTfPathMatchesTheReference() throws Exception {
        TransferFunctionImage pieces = TransferFunctionPresets.darkRampToWhite().bake(256),
                fetched = TestTransferFunctions.curved1D();
        assertTrue(
                PiecewiseLinearLookup.of(fetched, RaycastVariant.maxPieces()).isEmpty(), "a curve needs its texture");
        for (Dataset dataset : ENGINE_THEN_CTHEAD) {
            Volume v = dataset.load();
            ReferenceRenderer reference = new ReferenceRenderer(v);
            for (TextureFormat format : new TextureFormat[] {TextureFormat.R32F, TextureFormat.R16}) {
                for (TransferFunctionImage tf : new TransferFunctionImage[] {pieces, fetched}) {
                    for (CompositingMode mode :
                            new CompositingMode[] {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT}) {
                        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                                .mode(mode)
                                .transferFunction1D(tf)
                                .build();
                        int[] tfPieces = new int[1];
                        BufferedImage gpu = GLTestContext.get().call(gl -> {
                            VolumeTexture texture = new VolumeTexture(v, format);
                            texture.upload(gl);
                            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
                            try {
                                renderer.render(gl, s);
                                tfPieces[0] = renderer.variant().tfPieces();
                                return renderer.image(gl);
                            } finally {
                                renderer.dispose(gl);
                                texture.dispose(gl);
                            }
                        });
                        String label = v + " " + format + " " + mode.cliName()
                                + (tf == pieces ? " TF as pieces" : " TF texture");
                        assertEquals(tf == pieces, tfPieces[0] > 0, label + ": the variant's TF path");
                        ImageDifference d = ImageEvidence.assertMatchesReference(
                                label, gpu, reference.render(s).toImage(), IllConditionedRays.mask(v, s));
                        System.out.println(label + ": " + d);
                    }
                }
            }
        }
    }

    /** Shading (an extension both renderers implement, {@link Shading}) keeps the GPU at the reference too. */
    @Test
    void shadedCompositesMatchTheReference() throws Exception {
        for (Dataset dataset : ENGINE_THEN_CTHEAD) {
            Volume v = dataset.load();
            ReferenceRenderer reference = new ReferenceRenderer(v);
            for (CompositingMode mode :
                    new CompositingMode[] {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT}) {
                for (boolean twoD : new boolean[] {false, true}) {
                    RenderSettings.Builder b =
                            RenderSettings.builder(SIZE, SIZE).mode(mode).shading(Shading.DEFAULT);
                    RenderSettings s = (twoD
                                    ? b.transferFunction2D(TestTransferFunctions.boundaries2D())
                                    : b.transferFunction1D(TestTransferFunctions.ramp1D()))
                            .build();
                    boolean[] ill = IllConditionedRays.mask(v, s);
                    String label = v + " shaded " + mode.cliName() + (twoD ? " 2D" : " 1D");
                    ImageDifference d = ImageEvidence.assertMatchesReference(
                            label, gpu(v, s), reference.render(s).toImage(), ill);
                    System.out.println(label + ": " + d);
                }
            }
        }
    }

    @Test
    void frontToBackWithoutTerminationEqualsBackToFront() throws Exception {
        Volume v = engine();
        RenderSettings ftb = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .ertThreshold(1)
                .build();
        RenderSettings btf = ftb.toBuilder().mode(CompositingMode.BACK_TO_FRONT).build();
        ImageDifference d = ImageDifference.of(gpu(v, ftb), gpu(v, btf));
        System.out.println("ftb (ert 1) against btf: " + d);
        assertTrue(d.max() <= 1, d.toString()); // the two orders differ by float rounding only
    }

    @Test
    void earlyTerminationChangesLittleAndSavesSamples() throws Exception {
        Volume v = engine();
        RenderSettings on = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        RenderSettings off = on.toBuilder().ertThreshold(1).build();
        long[] samples = new long[2];
        BufferedImage a = GLTestContext.get().call(gl -> render(gl, v, on, samples, 0));
        BufferedImage b = GLTestContext.get().call(gl -> render(gl, v, off, samples, 1));
        ImageDifference d = ImageDifference.of(a, b);
        System.out.println("ert 0.99 against none: " + d + ", samples " + samples[0] + " against " + samples[1]);
        // stopping at A = 0.99 leaves out at most 1% of the colour: 2.55/255 at worst, far less on average
        assertTrue(d.rmse() < 1, d.toString());
        assertTrue(samples[0] < samples[1] * 0.9, "early termination saves samples");
    }

    @Test
    void opacityCorrectionConverges() throws Exception {
        Volume v = cthead();
        RenderSettings base = RenderSettings.builder(128, 128)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .ertThreshold(1)
                .build();
        BufferedImage truth = new ReferenceRenderer(v)
                .render(base.toBuilder().step(1.0 / 16).build())
                .toImage();
        double[] steps = {1, 0.5, 0.25};
        BufferedImage[] img = new BufferedImage[steps.length];
        double previous = Double.POSITIVE_INFINITY;
        for (int i = 0; i < steps.length; i++) {
            img[i] = gpu(v, base.toBuilder().step(steps[i]).build());
            double rmse = ImageDifference.of(img[i], truth).rmse();
            System.out.println("step " + steps[i] + ": RMSE against step 1/16 " + rmse);
            assertTrue(rmse < previous, "error falls with the step");
            previous = rmse;
        }
        ImageDifference half = ImageDifference.of(img[1], img[2]);
        assertTrue(half.rmse() < 2, "steps 0.5 and 0.25: " + half);
    }

    @Test
    void eyeInsideTheVolumeMatchesTheReference() throws Exception {
        Volume v = engine();
        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .camera(Camera.defaults().withOrbit(30, 20, 0.2))
                .build();
        BufferedImage gpu = gpu(v, s);
        ImageDifference d = ImageEvidence.assertMatchesReference(
                "eye inside", gpu, new ReferenceRenderer(v).render(s).toImage(), null);
        System.out.println("eye inside: " + d);
        assertTrue(VolumeRendererGLTest.nonBlank(gpu));
    }

    /**
     * CThead is 256×256×113 voxels at spacing 1:1:2, so its box is 256 wide, 256 high and 226 deep. Seen straight
     * along z in an orthographic view, the silhouette is a square; seen along x, it is 226/256 as wide as high.
     */
    @Test
    void ctheadHasItsPhysicalAspect() throws Exception {
        Volume v = cthead();
        RenderSettings.Builder b =
                RenderSettings.builder(SIZE, SIZE).mode(CompositingMode.MIP).background(new tiger.math.Rgb(0, 0, 1));
        double[] front = silhouette(gpu(
                v,
                b.camera(Camera.defaults().withOrbit(0, 0, 3).withOrthographic(1.2))
                        .build()));
        double[] side = silhouette(gpu(
                v,
                b.camera(Camera.defaults().withOrbit(90, 0, 3).withOrthographic(1.2))
                        .build()));
        double pixel = 1.2 / SIZE;
        assertEquals(1.0, front[0] * pixel, 2 * pixel, "front width");
        assertEquals(1.0, front[1] * pixel, 2 * pixel, "front height");
        assertEquals(226.0 / 256, side[0] * pixel, 2 * pixel, "side width is the depth");
        assertEquals(1.0, side[1] * pixel, 2 * pixel, "side height");
    }

    /** Width and height in pixels of the pixels that are not the (blue) background. */
    private static double[] silhouette(BufferedImage img) {
        int minX = Integer.MAX_VALUE, maxX = -1, minY = Integer.MAX_VALUE, maxY = -1;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if ((img.getRGB(x, y) & 0xFFFFFF) != 0x0000FF) {
                    minX = Math.min(minX, x);
                    maxX = Math.max(maxX, x);
                    minY = Math.min(minY, y);
                    maxY = Math.max(maxY, y);
                }
            }
        }
        return new double[] {maxX - minX + 1, maxY - minY + 1};
    }

    private static BufferedImage gpu(Volume v, RenderSettings s) throws Exception {
        return GLTestContext.get().call(gl -> render(gl, v, s, new long[1], 0));
    }

    private static BufferedImage render(
            com.jogamp.opengl.GL3ES3 gl, Volume v, RenderSettings s, long[] samples, int slot) {
        VolumeTexture texture = new VolumeTexture(v);
        texture.upload(gl);
        VolumeRenderer renderer = new VolumeRenderer(gl, texture);
        renderer.countRays(true);
        try {
            renderer.render(gl, s);
            samples[slot] = renderer.statistics(gl).samples();
            return renderer.image(gl);
        } finally {
            renderer.dispose(gl);
            texture.dispose(gl);
        }
    }
}
