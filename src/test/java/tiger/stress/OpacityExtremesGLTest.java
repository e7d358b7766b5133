package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.util.Map;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.Framebuffer;
import tiger.core.GLTestContext;
import tiger.core.Geometry;
import tiger.core.Pass;
import tiger.core.ShaderProgram;
import tiger.core.Texture3D;
import tiger.core.TextureFormat;
import tiger.math.Ray;
import tiger.math.Rgba;
import tiger.math.Vec3;
import tiger.render.CompositingMode;
import tiger.render.ImageDifference;
import tiger.render.ReferenceResult;
import tiger.render.RenderSettings;
import tiger.render.TestTransferFunctions;
import tiger.render.VolumeBox;
import tiger.render.VolumeField;
import tiger.stress.CompositingEmulator.Storage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * Opacity at its extremes on the GPU: a TF opaque everywhere, where the first sample alone decides the pixel; a
 * nearly transparent one over more than 10⁴ samples a ray, where float accumulation drifts; the renderer's
 * accumulated opacity against the slab integral as one medium is cut into up to 2^15 samples; and float16 against
 * float32 targets as the store of a running composite between passes (AccumulationErrorTest has the CPU model).
 */
@Tag("gl")
class OpacityExtremesGLTest {
    /** Reference steps of the rod cube: the widest texture llvmpipe takes (GL_MAX_3D_TEXTURE_SIZE). */
    private static final int ROD = 2048;
    /** The opacity per reference step of a medium whose optical depth over the rod is 1: A = 1 − 1/e. */
    private static final float ALPHA_DEPTH_ONE = (float) -Math.expm1(-1.0 / ROD);

    @Test
    void opaqueEverywhereTheFirstSampleDecides() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        RenderSettings opaque = RenderSettings.builder(64, 64)
                .transferFunction1D(TestTransferFunctions.colourRamp(1))
                .build();
        BufferedImage firstSamples = firstSampleColours(ml, opaque);
        GLTestContext.get().run(gl -> {
            GpuAndReference both = new GpuAndReference(gl, ml);
            try {
                for (CompositingMode order : CompositingEmulator.ORDERS) {
                    RenderComparison c = both.compare(
                                    gl,
                                    "α = 1, " + order.cliName(),
                                    opaque.toBuilder().mode(order).build())
                            .assertMatches();
                    System.out.println(c);
                    // the reference composites exactly the first-sample formula, in the same double operations
                    assertEquals(
                            0,
                            ImageDifference.of(c.reference().toImage(), firstSamples)
                                    .max(),
                            c.label());
                    if (order == CompositingMode.FRONT_TO_BACK) {
                        long hit = RenderComparison.nonBlackPixels(firstSamples);
                        assertEquals(hit, c.reference().samples(), "one sample a ray, then early termination");
                        assertEquals(hit, both.renderer().statistics(gl).samples(), "the GPU stops there too");
                    }
                }
            } finally {
                both.dispose(gl);
            }
            return null;
        });
    }

    /** Each pixel's TF colour at its ray's first sample point {@code t_in + Δ'/2} (black where the ray misses). */
    private static BufferedImage firstSampleColours(Volume volume, RenderSettings s) {
        VolumeBox box = VolumeBox.of(volume);
        VolumeField field = new VolumeField(volume, ValueRange.of(volume));
        BufferedImage img = new BufferedImage(s.width(), s.height(), BufferedImage.TYPE_INT_RGB);
        for (int py = 0; py < s.height(); py++) {
            for (int px = 0; px < s.width(); px++) {
                Ray ray = s.camera().ray(px, py, s.width(), s.height());
                VolumeBox.Segment segment = box.clip(ray).orElse(null);
                if (segment == null) continue;
                int n = (int) Math.ceil(segment.length() / (s.step() * box.referenceStep()));
                Vec3 p = box.toTexture(ray.at(segment.tIn() + 0.5 * (segment.length() / n)));
                Rgba c = s.transferFunction1D().lookup1D(field.value(p.x(), p.y(), p.z()));
                img.setRGB(
                        px,
                        py,
                        ReferenceResult.quantize(c.r()) << 16
                                | ReferenceResult.quantize(c.g()) << 8
                                | ReferenceResult.quantize(c.b()));
            }
        }
        return img;
    }

    @Test
    void nearlyTransparentOverTenThousandSamplesAgrees() throws Exception {
        Volume rod = StressVolumes.rodCube(ROD, (i, j, k) -> i);
        double step = 1 / 8.0;
        float alpha = 1e-4f;
        RenderSettings s = RenderSettings.builder(24, 24)
                .step(step)
                .ertThreshold(1)
                .transferFunction1D(TestTransferFunctions.colourRamp(alpha))
                .build();
        GLTestContext.get().run(gl -> {
            assumeTrue(Texture3D.maxSize(gl) >= ROD, "needs 3D textures " + ROD + " wide");
            GpuAndReference both = new GpuAndReference(gl, rod);
            try {
                RenderComparison ftb = both.compare(gl, "α = 1e-4 ftb", s).assertMatches();
                RenderSettings backToFront =
                        s.toBuilder().mode(CompositingMode.BACK_TO_FRONT).build();
                RenderComparison btf =
                        both.compare(gl, "α = 1e-4 btf", backToFront).assertMatches();
                long rays = RenderComparison.nonBlackPixels(ftb.reference().toImage());
                assertTrue(ftb.reference().samples() >= 10_000 * rays, "over 10⁴ samples a ray on average");
                double worst = 0, orders = 0;
                for (int i = 0; i < ftb.gpuRgb().length; i++) {
                    double reference = channel(ftb.reference(), i);
                    worst = Math.max(worst, Math.abs(ftb.gpuRgb()[i] - reference));
                    worst = Math.max(worst, Math.abs(btf.gpuRgb()[i] - reference));
                    orders = Math.max(orders, Math.abs(ftb.gpuRgb()[i] - btf.gpuRgb()[i]));
                }
                System.out.printf(
                        "α = 1e-4, %d samples a ray: %s; %s; largest float error %.1e, ftb against " + "btf %.1e%n",
                        ftb.reference().samples() / rays, ftb, btf, worst, orders);
                // The float opacity correction (its float 1 − α, and pow = exp2(e·log2(·)) with e = Δ'/δ) puts an
                // error ε of up to about (1 + e)·2^-24 on every α', the same on every sample, which moves
                // A = 1 − (1 − α')^n by n·(1 − A)·ε = (1 − A)·ln(1/(1 − A))·ε/α' ≤ ε/(2.718·α'), in either order
                // (float32 accumulation adds far less, AccumulationErrorTest).
                double alphaPrime = -Math.expm1(step * Math.log1p(-alpha));
                double bound = (1 + step) * 0x1p-24 / (Math.E * alphaPrime);
                assertTrue(worst <= bound, "float error " + worst + " over the bound " + bound);
            } finally {
                both.dispose(gl);
            }
            return null;
        });
    }

    /** Float channel {@code i} of the reference, in the GPU's layout of 3 floats a pixel, rows top first. */
    private static double channel(ReferenceResult r, int i) {
        int px = i / 3 % r.width(), py = i / 3 / r.width();
        return i % 3 == 0
                ? r.pixel(px, py).r()
                : i % 3 == 1 ? r.pixel(px, py).g() : r.pixel(px, py).b();
    }

    @Test
    void rendererAccumulatesTheSlabIntegralInFloat32() throws Exception {
        Volume rod = StressVolumes.rodCube(ROD, (i, j, k) -> 0);
        double exact = CompositingEmulator.exact(ALPHA_DEPTH_ONE, ROD);
        RenderSettings base = RenderSettings.builder(1, 1)
                .camera(StressVolumes.ALONG_X)
                .ertThreshold(1)
                .transferFunction1D(TestTransferFunctions.constant(1, 1, 1, ALPHA_DEPTH_ONE))
                .build();
        GLTestContext.get().run(gl -> {
            assumeTrue(Texture3D.maxSize(gl) >= ROD, "needs 3D textures " + ROD + " wide");
            GpuAndReference both = new GpuAndReference(gl, rod);
            try {
                System.out.println("| samples | renderer ftb | renderer btf | reference |");
                for (int n : new int[] {1 << 7, 1 << 10, 1 << 13, 1 << 15}) {
                    StringBuilder row = new StringBuilder(String.format("| %,9d |", n));
                    double referenceError = 0;
                    for (CompositingMode order : CompositingEmulator.ORDERS) {
                        RenderSettings s = base.toBuilder()
                                .step((double) ROD / n)
                                .mode(order)
                                .build();
                        RenderComparison c = both.compare(gl, n + " samples " + order.cliName(), s);
                        assertEquals(n, both.renderer().statistics(gl).samples(), c.label() + " took every sample");
                        referenceError = c.reference().pixel(0, 0).r() - exact;
                        assertEquals(0, referenceError, 1e-12, c.label() + ": the reference is the integral");
                        double error = c.gpuRgb()[0] - exact;
                        row.append(String.format(" %+.1e |", error));
                        // The float opacity correction puts an error of up to about (1 + e)·2^-24 on every α' (see
                        // above; e = Δ'/δ = ROD/n), the same on every sample, which moves A by n·(1 − A) times
                        // that; twice that covers the accumulation's own rounding.
                        double bound = n * (1 - exact) * (1 + (double) ROD / n) * 0x1p-23;
                        assertTrue(Math.abs(error) <= bound, c.label() + ": error " + error + ", bound " + bound);
                    }
                    System.out.println(row.append(String.format(" %+.1e |", referenceError)));
                }
            } finally {
                both.dispose(gl);
            }
            return null;
        });
    }

    @Test
    void float32TargetsKeepWhatFloat16TargetsLose() throws Exception {
        System.out.println(
                "| samples | order | float32 target | float16 target | float16 model: nearest " + "| toward zero |");
        GLTestContext.get().run(gl -> {
            for (CompositingMode order : CompositingEmulator.ORDERS) {
                for (int n : new int[] {1 << 7, 1 << 10, 1 << 13}) {
                    float alpha = (float) -Math.expm1(-1.0 / n);
                    double exact = CompositingEmulator.exact(alpha, n);
                    double full = accumulateThroughTargets(gl, order, TextureFormat.RGBA32F, alpha, n) - exact;
                    double half = accumulateThroughTargets(gl, order, TextureFormat.RGBA16F, alpha, n) - exact;
                    double nearest = CompositingEmulator.accumulate(order, Storage.FLOAT16, alpha, n) - exact;
                    double towardZero =
                            CompositingEmulator.accumulate(order, Storage.FLOAT16_TOWARD_ZERO, alpha, n) - exact;
                    System.out.printf(
                            "| %,9d | %s | %+.1e | %+.1e | %+.1e | %+.1e |%n",
                            n, order.cliName(), full, half, nearest, towardZero);
                    String label = order.cliName() + ", " + n + " samples";
                    // float32 storage: the CPU model's bound n·2^-25 (AccumulationErrorTest)
                    assertTrue(Math.abs(full) <= n * 0x1p-25, label + ", float32: " + full);
                    // float16 storage ends where the model of one of the roundings a GL implementation may use says
                    // (nearest, or toward zero as llvmpipe), within one float16 ulp of A (2^-11), since a fused
                    // multiply-add may move single roundings; from 2^10 samples both are visibly wrong
                    // (AccumulationErrorTest)
                    assertTrue(
                            Math.abs(half - nearest) <= 0x1p-11 || Math.abs(half - towardZero) <= 0x1p-11,
                            label + ", float16 " + half + ", models " + nearest + ", " + towardZero);
                    if (n >= 1 << 10) assertTrue(Math.abs(half) > 1 / 255.0, label + ", float16: " + half);
                }
            }
            return null;
        });
    }

    /**
     * Composites {@code n} samples of opacity {@code alpha} one pass each, the running opacity kept in a 1×1 target
     * of {@code format} between passes (two targets in turn), and reads it back.
     */
    private static float accumulateThroughTargets(
            GL3ES3 gl, CompositingMode order, TextureFormat format, float alpha, int n) {
        Map<String, String> defines = order == CompositingMode.BACK_TO_FRONT ? Map.of("BACK_TO_FRONT", "1") : Map.of();
        ShaderProgram program = ShaderProgram.load(gl, "common/fullscreen.vert", "test/accumulate.frag", defines);
        Geometry triangle = Geometry.fullScreenTriangle();
        Framebuffer[] targets = {
            new Framebuffer("running.a", false, format), new Framebuffer("running.b", false, format)
        };
        try {
            Pass[] steps = new Pass[2];
            for (int t = 0; t < 2; t++) {
                targets[t].resize(gl, 1, 1);
                targets[t].bind(gl);
                gl.glClearColor(0, 0, 0, 0);
                gl.glClear(GL.GL_COLOR_BUFFER_BIT);
                steps[t] = new Pass("step", program, triangle, targets[1 - t])
                        .input("previous", targets[t], 0)
                        .clearColour(null);
                steps[t].uniforms().setFloat("alpha", alpha);
            }
            for (int k = 0; k < n; k++) steps[k % 2].render(gl);
            return targets[n % 2].readFloats(gl, 0)[3];
        } finally {
            for (Framebuffer f : targets) f.dispose(gl);
            triangle.dispose(gl);
            program.dispose(gl);
        }
    }
}
