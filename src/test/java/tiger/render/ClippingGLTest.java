package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.math.Camera;
import tiger.math.Vec3;
import tiger.tf.TransferFunctionImage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The crop box and clip planes of docs/rendering.md section 8 on the GPU against the CPU reference, on Marschner–Lobb
 * 41³, CThead and the engine: a ray's segment is the box ∩ crop box ∩ half-spaces, and its samples are the
 * contract's on that segment, so the two renderers differ by float32 rounding as without clipping. Tolerance: the
 * contract's RMSE 0.5/255 and max 3/255 (the max leaving out the rays whose sample count float32 cannot decide,
 * {@link IllConditionedRays}); and the bound measured without clipping, RMSE 0.02/255 and max 1/255.
 */
@Tag("gl")
class ClippingGLTest {
    private static final int SIZE = 256;
    private static final Clipping CROP = Clipping.NONE.withCrop(new Vec3(0.15, 0.1, 0.3), new Vec3(0.85, 0.75, 1));
    private static final Clipping PLANES = Clipping.NONE.withPlanes(
            List.of(new ClipPlane(new Vec3(1, 0.5, 0.2), 0.05), new ClipPlane(new Vec3(-0.3, 1, -0.6), 0.15)));
    static final Clipping BOTH = PLANES.withCrop(CROP.cropMin(), CROP.cropMax());

    @Test
    void croppedAndClippedImagesMatchTheReference() throws Exception {
        double worstRmse = 0;
        int worstMax = 0;
        for (Volume v :
                new Volume[] {SyntheticVolumes.marschnerLobb(), RealDataGLTest.cthead(), RealDataGLTest.engine()}) {
            ReferenceRenderer reference = new ReferenceRenderer(v);
            TransferFunctionImage ramp = TestTransferFunctions.ramp1D();
            // the viewer's plane facing the camera: keeps what lies beyond the look-at point
            Vec3 forward = Camera.defaults().forward();
            List<RenderSettings> cases = List.of(
                    RenderSettings.builder(SIZE, SIZE)
                            .transferFunction1D(ramp)
                            .shading(Shading.DEFAULT)
                            .clipping(CROP)
                            .build(),
                    RenderSettings.builder(SIZE, SIZE)
                            .transferFunction1D(ramp)
                            .clipping(PLANES)
                            .build(),
                    RenderSettings.builder(SIZE, SIZE)
                            .mode(CompositingMode.BACK_TO_FRONT)
                            .transferFunction2D(TestTransferFunctions.boundaries2D())
                            .clipping(BOTH)
                            .build(),
                    RenderSettings.builder(SIZE, SIZE)
                            .mode(CompositingMode.MIP)
                            .clipping(BOTH)
                            .build(),
                    RenderSettings.builder(SIZE, SIZE)
                            .mode(CompositingMode.AIP)
                            .transferFunction1D(ramp)
                            .clipping(BOTH)
                            .build(),
                    RenderSettings.builder(SIZE, SIZE)
                            .transferFunction1D(ramp)
                            .shading(Shading.DEFAULT)
                            .clipping(Clipping.NONE.withPlanes(List.of(new ClipPlane(forward.times(-1), 0))))
                            .build());
            String[] names = {
                "crop, ftb shaded",
                "two planes, ftb",
                "crop and planes, btf 2D",
                "crop and planes, mip",
                "crop and planes, aip 1D",
                "plane facing the camera, ftb shaded"
            };
            List<BufferedImage> gpu = render(v, cases);
            for (int i = 0; i < cases.size(); i++) {
                RenderSettings s = cases.get(i);
                boolean[] ill = IllConditionedRays.mask(v, s);
                ImageDifference d =
                        ImageDifference.of(gpu.get(i), reference.render(s).toImage(), ill);
                String label = v + ", " + names[i];
                System.out.println(label + ": " + d + " (max over all but " + IllConditionedRays.count(ill) + " rays)");
                assertTrue(d.rmse() <= 0.5 && d.max() <= 3, label + ": " + d);
                worstRmse = Math.max(worstRmse, d.rmse());
                worstMax = Math.max(worstMax, d.max());
                BufferedImage whole = render(
                                v, List.of(s.toBuilder().clipping(Clipping.NONE).build()))
                        .get(0);
                assertTrue(ImageDifference.of(gpu.get(i), whole).rmse() > 1, label + ": the clipping shows");
            }
        }
        System.out.printf("clipping, worst over all cases: RMSE %.4f/255, max %d/255%n", worstRmse, worstMax);
        // measured RMSE 0.007/255 and max 1/255, as without clipping: float32 rounding of the same samples
        assertTrue(worstRmse <= 0.02 && worstMax <= 1, "clipping keeps the unclipped agreement");
    }

    /** Half-spaces that keep nothing of the box leave the background, without a sample. */
    @Test
    void clippingEverythingAwayShowsTheBackground() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb();
        RenderSettings s = RenderSettings.builder(64, 64)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .background(new tiger.math.Rgb(0, 0, 1))
                .clipping(Clipping.NONE.withPlanes(
                        List.of(new ClipPlane(new Vec3(1, 0, 0), -0.1), new ClipPlane(new Vec3(-1, 0, 0), -0.1))))
                .build();
        Frame f = frames(v, List.of(s)).get(0);
        BufferedImage img = f.image();
        assertEquals(0, f.statistics().samples());
        for (int y = 0; y < 64; y++) {
            for (int x = 0; x < 64; x++) assertEquals(0x0000FF, img.getRGB(x, y) & 0xFFFFFF);
        }
    }

    /**
     * Empty-space skipping leaps inside the clipped segment only, over the same samples: on and off give the same
     * image bit for bit, and the leaps still save samples (engine, the narrow band of SkippingGLTest).
     */
    @Test
    void skippingInsideAClippedSegmentChangesNothing() throws Exception {
        Volume v = RealDataGLTest.engine();
        RenderSettings on = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(SkippingGLTest.narrowBand())
                .clipping(BOTH)
                .build();
        RenderSettings off = on.toBuilder().skipEmptySpace(false).build();
        List<Frame> f = frames(v, List.of(on, off));
        ImageDifference d = ImageDifference.of(f.get(0).image(), f.get(1).image());
        long leaping = f.get(0).statistics().samples(),
                walking = f.get(1).statistics().samples();
        System.out.println("clipped, skipping on against off: " + d + ", samples " + leaping + " against " + walking);
        assertTrue(f.get(0).skipped(), "the narrow band leaps");
        assertEquals(0, d.max(), d.toString());
        assertTrue(leaping < walking / 2, "leaps save samples in the clipped segment");
    }

    /** One frame's image, its statistics and whether it leapt over empty space. */
    record Frame(BufferedImage image, RayStatistics statistics, boolean skipped) {}

    /** Renders each of {@code cases} with one renderer of {@code v}. */
    static List<Frame> frames(Volume v, List<RenderSettings> cases) throws Exception {
        return GLTestContext.get().call(gl -> {
            VolumeTexture texture = new VolumeTexture(v);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            renderer.countRays(true);
            try {
                List<Frame> out = new ArrayList<>();
                for (RenderSettings s : cases) {
                    renderer.render(gl, s);
                    out.add(new Frame(
                            renderer.image(gl),
                            renderer.statistics(gl),
                            renderer.variant().emptySpaceSkipping()));
                }
                return out;
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
        });
    }

    private static List<BufferedImage> render(Volume v, List<RenderSettings> cases) throws Exception {
        return frames(v, cases).stream().map(Frame::image).toList();
    }
}
