package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.math.Rgb;
import tiger.tf.TransferFunctionImage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

class ReferenceRendererTest {
    private static final double EPS = 1e-9;
    /** Looking down −z at the box, every ray parallel to the z axis. */
    private static final Camera STRAIGHT_ON =
            Camera.defaults().withOrbit(0, 0, 3).withOrthographic(1.2);

    private static final Rgb GREY_BLUE = new Rgb(0.2, 0.4, 0.6);

    private static TransferFunctionImage uniformTf(float r, float g, float b, float alpha) {
        return TransferFunctionImage.fromRgba(1, 1, new float[] {r, g, b, alpha});
    }

    /** Colour rises with the value, opacity too; enough to saturate some rays of the Marschner–Lobb signal. */
    private static TransferFunctionImage rampTf(int w, int h) {
        float[] rgba = new float[w * h * 4];
        for (int row = 0; row < h; row++) {
            for (int x = 0; x < w; x++) {
                float v = (x + 0.5f) / w, y = (row + 0.5f) / h;
                int at = (row * w + x) * 4;
                rgba[at] = v;
                rgba[at + 1] = 1 - v;
                rgba[at + 2] = y;
                rgba[at + 3] = Math.min(1, v * v * (0.5f + y));
            }
        }
        return TransferFunctionImage.fromRgba(w, h, rgba);
    }

    private static void assertPixel(Rgb expected, Rgb actual, double eps) {
        assertEquals(expected.r(), actual.r(), eps, () -> "r of " + actual);
        assertEquals(expected.g(), actual.g(), eps, () -> "g of " + actual);
        assertEquals(expected.b(), actual.b(), eps, () -> "b of " + actual);
    }

    /** A box 1 × 1 × ¼ of uniform opacity seen face on: every ray crosses L = ¼ = 4δ of it. */
    @Test
    void uniformSlabSeenStraightOnMatchesTheAnalyticOpacity() {
        Volume slab = SyntheticVolumes.constant(16, 16, 4, 3);
        float alpha = 0.3f;
        double expectedA = 1 - Math.pow(1.0 - alpha, 4);
        Rgb colour = new Rgb(1, 0.5, 0.25);
        Rgb expected = new Rgb(
                expectedA * colour.r() + (1 - expectedA) * GREY_BLUE.r(),
                expectedA * colour.g() + (1 - expectedA) * GREY_BLUE.g(),
                expectedA * colour.b() + (1 - expectedA) * GREY_BLUE.b());
        for (CompositingMode mode :
                new CompositingMode[] {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT}) {
            for (double step : new double[] {0.5, 0.3, 1.7}) {
                for (boolean jitter : new boolean[] {false, true}) {
                    RenderSettings settings = RenderSettings.builder(10, 10)
                            .mode(mode)
                            .camera(STRAIGHT_ON)
                            .step(step)
                            .jitter(jitter)
                            .ertThreshold(1)
                            .background(GREY_BLUE)
                            .transferFunction1D(uniformTf(1, 0.5f, 0.25f, alpha))
                            .build();
                    ReferenceResult result = new ReferenceRenderer(slab).render(settings);
                    // pixel centres at x = −0.54 + 0.12·px: columns and rows 1..8 hit the box, 0 and 9 miss it
                    for (int py = 0; py < 10; py++) {
                        for (int px = 0; px < 10; px++) {
                            boolean hit = px > 0 && px < 9 && py > 0 && py < 9;
                            assertPixel(hit ? expected : GREY_BLUE, result.pixel(px, py), EPS);
                        }
                    }
                    long perRay = (long) Math.ceil(0.25 / (step / 16));
                    assertEquals(64 * perRay, result.samples(), mode + " step " + step);
                }
            }
        }
    }

    /**
     * Opaque geometry ends the ray (docs/rendering.md section 8): a plane z = z_g facing the camera, seen down −z
     * through the slab of half-depth ⅛ = 2δ. Inside the slab at z_g = 0 each ray keeps L = ⅛ = 2δ, so
     * {@code A = 1 − (1 − α)²} over the plane's colour and the pixel is opaque; in front of the slab the pixel is the
     * plane's colour and no sample is taken; behind it the plane is just the background.
     */
    @Test
    void opaqueGeometryEndsTheRayAndIsItsBackground() {
        Volume slab = SyntheticVolumes.constant(16, 16, 4, 3);
        float alpha = 0.3f;
        Rgb colour = new Rgb(1, 0.5, 0.25), plane = new Rgb(0.9, 0.1, 0.3);
        RenderSettings settings = RenderSettings.builder(10, 10)
                .camera(STRAIGHT_ON)
                .ertThreshold(1)
                .background(GREY_BLUE)
                .transferFunction1D(uniformTf(1, 0.5f, 0.25f, alpha))
                .build();
        ReferenceRenderer renderer = new ReferenceRenderer(slab);
        double a = 1 - Math.pow(1.0 - alpha, 2);
        Rgb inside = new Rgb(
                a * colour.r() + (1 - a) * plane.r(),
                a * colour.g() + (1 - a) * plane.g(),
                a * colour.b() + (1 - a) * plane.b());
        ReferenceResult cut = renderer.render(settings, planeAt(0, plane));
        ReferenceResult front = renderer.render(settings, planeAt(0.5, plane));
        ReferenceResult behind = renderer.render(settings, planeAt(-1, plane));
        ReferenceResult asBackground =
                renderer.render(settings.toBuilder().background(plane).build());
        assertEquals(0, front.samples(), "geometry in front of the box leaves nothing to sample");
        for (int py = 0; py < 10; py++) {
            for (int px = 0; px < 10; px++) {
                boolean hit = px > 0 && px < 9 && py > 0 && py < 9;
                assertPixel(hit ? inside : plane, cut.pixel(px, py), EPS);
                assertEquals(1, cut.alpha(px, py), EPS, "over the plane the pixel is opaque");
                assertPixel(plane, front.pixel(px, py), EPS);
                assertPixel(asBackground.pixel(px, py), behind.pixel(px, py), EPS);
            }
        }
    }

    /** The plane z = {@code z} facing +z, of colour {@code c}, for rays running down −z. */
    private static OpaqueSurfaces planeAt(double z, Rgb c) {
        return ray ->
                new OpaqueSurfaces.Hit((ray.origin().z() - z) / -ray.direction().z(), c);
    }

    /** A ramp 0..7 along z seen down −z at step ½: 16 samples whose clamped values have max 1, min 0 and mean ½. */
    @Test
    void projectionsOfARampAlongTheViewAxis() {
        Volume ramp = SyntheticVolumes.ramp(8, 8, 8, 2);
        double[] expected = {1, 0.5, 0};
        CompositingMode[] modes = {CompositingMode.MIP, CompositingMode.AIP, CompositingMode.MINIP};
        for (int m = 0; m < 3; m++) {
            RenderSettings settings = RenderSettings.builder(4, 4)
                    .mode(modes[m])
                    .camera(STRAIGHT_ON)
                    .background(GREY_BLUE)
                    .build();
            ReferenceResult result = new ReferenceRenderer(ramp).render(settings);
            double v = expected[m];
            assertPixel(new Rgb(v, v, v), result.pixel(1, 2), 1e-12);
            assertEquals(16 * 16, result.samples(), "16 samples in each of the 16 rays");
        }
    }

    @Test
    void projectionThroughATransferFunctionShowsTfOfTheValueUncorrected() {
        Volume ramp = SyntheticVolumes.ramp(8, 8, 8, 2);
        TransferFunctionImage tf = TransferFunctionImage.fromRgba(2, 1, new float[] {0, 0, 0, 0, 1, 0.5f, 0, 0.8f});
        RenderSettings settings = RenderSettings.builder(4, 4)
                .mode(CompositingMode.MIP)
                .camera(STRAIGHT_ON)
                .background(GREY_BLUE)
                .transferFunction1D(tf)
                .step(0.1)
                .build();
        Rgb pixel = new ReferenceRenderer(ramp).render(settings).pixel(2, 1);
        assertPixel(new Rgb(0.8 + 0.2 * 0.2, 0.4 + 0.2 * 0.4, 0.2 * 0.6), pixel, 1e-7);
    }

    @Test
    void frontToBackWithoutTerminationEqualsBackToFront() {
        Volume ml = SyntheticVolumes.marschnerLobb();
        for (RenderSettings.Builder b : new RenderSettings.Builder[] {
            RenderSettings.builder(24, 24).transferFunction1D(rampTf(64, 1)),
            RenderSettings.builder(24, 24)
                    .transferFunction2D(rampTf(16, 8))
                    .jitter(true)
                    .seed(3)
        }) {
            ReferenceRenderer renderer = new ReferenceRenderer(ml);
            ReferenceResult ftb = renderer.render(
                    b.mode(CompositingMode.FRONT_TO_BACK).ertThreshold(1).build());
            ReferenceResult btf =
                    renderer.render(b.mode(CompositingMode.BACK_TO_FRONT).build());
            assertEquals(ftb.samples(), btf.samples());
            double maxChannel = 0;
            for (int py = 0; py < 24; py++) {
                for (int px = 0; px < 24; px++) {
                    assertPixel(btf.pixel(px, py), ftb.pixel(px, py), EPS);
                    maxChannel = Math.max(maxChannel, ftb.pixel(px, py).r());
                }
            }
            assertTrue(maxChannel > 0.3, "the scene is not blank");
        }
    }

    @Test
    void earlyTerminationSavesSamplesAndChangesLittle() {
        Volume ml = SyntheticVolumes.marschnerLobb();
        TransferFunctionImage opaque = uniformTf(0.9f, 0.6f, 0.3f, 0.5f);
        RenderSettings.Builder b = RenderSettings.builder(16, 16).transferFunction1D(opaque);
        ReferenceRenderer renderer = new ReferenceRenderer(ml);
        ReferenceResult all = renderer.render(b.ertThreshold(1).build());
        ReferenceResult early = renderer.render(b.ertThreshold(0.99).build());
        assertTrue(early.samples() < all.samples() / 2, early.samples() + " of " + all.samples());
        for (int py = 0; py < 16; py++) {
            for (int px = 0; px < 16; px++) assertPixel(all.pixel(px, py), early.pixel(px, py), 0.01);
        }
    }

    /** Eye at z = 0.2 inside a uniform cube: the one central ray runs 0.7 = 5.6δ through it. */
    @Test
    void eyeInsideTheBoxStartsAtTheEye() {
        Volume cube = SyntheticVolumes.constant(8, 8, 8, 1);
        float alpha = 0.2f;
        Camera inside = Camera.defaults().withOrbit(0, 0, 0.2);
        RenderSettings.Builder b =
                RenderSettings.builder(1, 1).camera(inside).transferFunction1D(uniformTf(1, 1, 1, alpha));
        double expected = 1 - Math.pow(1.0 - alpha, 0.7 * 8);
        assertPixel(
                new Rgb(expected, expected, expected),
                new ReferenceRenderer(cube).render(b.build()).pixel(0, 0),
                EPS);

        ReferenceResult wide = new ReferenceRenderer(cube)
                .render(b.size(32, 24).camera(inside.withPerspective(90)).build());
        for (int py = 0; py < 24; py++) {
            for (int px = 0; px < 32; px++)
                assertTrue(wide.pixel(px, py).r() > 0.5, "pixel " + px + ", " + py + " not blank");
        }
    }

    @Test
    void raysAlongFacesAndEdgesGiveNoNaN() {
        Volume ml = SyntheticVolumes.marschnerLobb(9);
        TransferFunctionImage tf = rampTf(32, 4);
        Camera[] cameras = {
            Camera.defaults().withOrbit(0, 0, 3).withOrthographic(2), // 2×2 rays exactly along the box's edges
            Camera.defaults().withOrbit(0, 0, 3).withOrthographic(1.2),
            Camera.defaults().withOrbit(90, 0, 3).withOrthographic(1),
            Camera.defaults().withOrbit(0, 90, 3),
            Camera.defaults().withOrbit(45, -90, 0.3),
        };
        for (Camera camera : cameras) {
            for (int size : new int[] {2, 33}) {
                for (RenderSettings s : new RenderSettings[] {
                    RenderSettings.builder(size, size)
                            .camera(camera)
                            .transferFunction2D(tf)
                            .build(),
                    RenderSettings.builder(size, size)
                            .camera(camera)
                            .mode(CompositingMode.AIP)
                            .build()
                }) {
                    ReferenceResult result = new ReferenceRenderer(ml).render(s);
                    for (int py = 0; py < size; py++) {
                        for (int px = 0; px < size; px++) {
                            Rgb p = result.pixel(px, py);
                            assertTrue(
                                    Double.isFinite(p.r() + p.g() + p.b()),
                                    camera + " pixel " + px + ", " + py + ": " + p);
                        }
                    }
                }
            }
        }
        ReferenceResult edges = new ReferenceRenderer(ml)
                .render(RenderSettings.builder(2, 2)
                        .camera(cameras[0])
                        .mode(CompositingMode.MIP)
                        .build());
        assertEquals(4 * 18, edges.samples(), "rays along the edges lie in the box and are sampled");
    }

    @Test
    void imageQuantizesAsTheContractSays() {
        assertEquals(128, ReferenceResult.quantize(0.5));
        assertEquals(0, ReferenceResult.quantize(-0.2));
        assertEquals(255, ReferenceResult.quantize(1.7));
        assertEquals(1, ReferenceResult.quantize(0.5 / 255 + 1e-12));
        Volume ramp = SyntheticVolumes.ramp(8, 8, 8, 2);
        RenderSettings s = RenderSettings.builder(10, 10)
                .mode(CompositingMode.AIP)
                .camera(STRAIGHT_ON)
                .background(GREY_BLUE)
                .build();
        BufferedImage image = new ReferenceRenderer(ramp).render(s).toImage();
        assertEquals(BufferedImage.TYPE_INT_RGB, image.getType());
        assertEquals(0x808080, image.getRGB(5, 4) & 0xFFFFFF);
        assertEquals(
                ReferenceResult.quantize(0.2) << 16
                        | ReferenceResult.quantize(0.4) << 8
                        | ReferenceResult.quantize(0.6),
                image.getRGB(0, 0) & 0xFFFFFF);
    }
}
