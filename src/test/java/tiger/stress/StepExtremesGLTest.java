package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.core.Texture3D;
import tiger.math.Ray;
import tiger.render.CompositingMode;
import tiger.render.ReferenceRenderer;
import tiger.render.ReferenceResult;
import tiger.render.RenderSettings;
import tiger.render.TestTransferFunctions;
import tiger.render.VolumeBox;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * Sampling steps at their extremes: from 4 voxels down to 1/64 voxel against the reference, the opacity correction
 * against the analytic integral of a constant-density slab at every step, every shader loop bounded, and rays that
 * need more samples than a driver runs or than an int counts.
 */
@Tag("gl")
class StepExtremesGLTest {
    /** 4 voxels, halving down to 1/64 voxel. */
    private static final double[] STEPS = {4, 2, 1, 0.5, 0.25, 0.125, 1 / 16.0, 1 / 32.0, 1 / 64.0};

    @Test
    void everyStepFromFourVoxelsToOneSixtyFourthMatchesTheReference() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        RenderSettings base = RenderSettings.builder(32, 32)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        GLTestContext.get().run(gl -> {
            GpuAndReference both = new GpuAndReference(gl, ml);
            try {
                for (double step : STEPS) {
                    for (CompositingMode order : CompositingEmulator.ORDERS) {
                        RenderSettings s =
                                base.toBuilder().step(step).mode(order).build();
                        System.out.println(both.compare(gl, "step " + step + " " + order.cliName(), s)
                                .assertMatches());
                    }
                }
            } finally {
                both.dispose(gl);
            }
            return null;
        });
    }

    @Test
    void opacityCorrectionMatchesTheSlabIntegralAtEveryStep() throws Exception {
        Volume slab = StressVolumes.rodCube(64, (i, j, k) -> 0);
        VolumeBox box = VolumeBox.of(slab);
        float[] alphas = {1e-3f, 0.05f, 0.3f};
        GLTestContext.get().run(gl -> {
            GpuAndReference both = new GpuAndReference(gl, slab);
            try {
                System.out.println("| step (voxels) | largest GPU error at α = 1e-3 | 0.05 | 0.3 |");
                for (double step : STEPS) {
                    StringBuilder row = new StringBuilder(String.format("| %s |", step));
                    for (float alpha : alphas) {
                        RenderSettings s = RenderSettings.builder(10, 10)
                                .step(step)
                                .ertThreshold(1)
                                .transferFunction1D(TestTransferFunctions.constant(1, 1, 1, alpha))
                                .build();
                        RenderComparison c = both.compare(gl, "slab α = " + alpha + ", step " + step, s);
                        row.append(String.format(" %.1e |", checkSlab(c, box, s, alpha)));
                    }
                    System.out.println(row);
                }
            } finally {
                both.dispose(gl);
            }
            return null;
        });
    }

    /**
     * Checks every pixel of a white constant-density slab against {@code A = 1 − (1 − α)^(L/δ)} of its ray's exact
     * length L; returns the largest GPU error.
     */
    private static double checkSlab(RenderComparison c, VolumeBox box, RenderSettings s, float alpha) {
        double worst = 0;
        for (int py = 0; py < s.height(); py++) {
            for (int px = 0; px < s.width(); px++) {
                Ray ray = s.camera().ray(px, py, s.width(), s.height());
                double length = box.clip(ray).map(VolumeBox.Segment::length).orElse(0.0);
                double depth = length / box.referenceStep();
                double exact = CompositingEmulator.exact(alpha, depth);
                double n = Math.ceil(length / (s.step() * box.referenceStep()));
                assertEquals(exact, c.reference().pixel(px, py).r(), 1e-12, c.label() + ": the reference is exact");
                // The float opacity correction puts up to about (1 + e)·2^-24 on each α' (e = Δ'/δ), which moves A
                // by n·(1 − A) times that (OpacityExtremesGLTest); the float ray length, good to about 2^-20 world
                // units at these distances, moves the optical depth by (2^-20/δ)·ln(1/(1 − α)) and A by (1 − A) times
                // that; and each of the n steps rounds the running sum by up to 2^-24 (AccumulationErrorTest).
                double depthError = 0x1p-20 / box.referenceStep() * -Math.log1p(-alpha);
                double bound = (1 - exact) * (n * (1 + depth / Math.max(n, 1)) * 0x1p-24 + depthError) + n * 0x1p-24;
                double error = Math.abs(c.gpuRgb()[3 * (py * s.width() + px)] - exact);
                assertTrue(
                        error <= bound,
                        c.label() + " at (" + px + ", " + py + "): error " + error + ", bound " + bound);
                worst = Math.max(worst, error);
            }
        }
        return worst;
    }

    @Test
    void theReferenceBoundsTheSamplesOfAVanishinglySmallStep() {
        Volume slab = StressVolumes.rodCube(64, (i, j, k) -> 0);
        float alpha = 0.05f;
        RenderSettings s = RenderSettings.builder(1, 1)
                .camera(StressVolumes.ALONG_X)
                .step(1e-7)
                .ertThreshold(1)
                .transferFunction1D(TestTransferFunctions.constant(1, 1, 1, alpha))
                .build();
        ReferenceResult r =
                assertTimeoutPreemptively(Duration.ofSeconds(10), () -> new ReferenceRenderer(slab).render(s));
        assertEquals(ReferenceRenderer.MAX_SAMPLES_PER_RAY, r.samples(), "6.4e8 samples asked for, the bound taken");
        assertEquals(
                CompositingEmulator.exact(alpha, 64), r.pixel(0, 0).r(), 1e-12, "the longer pieces still integrate");
    }

    @Test
    void theRendererBoundsItsSamplesLikeTheReference() throws Exception {
        Volume rod = StressVolumes.rodCube(2048, StressVolumes.random(14, 0, 1, false));
        // every mode, without early exits, so that each takes all the samples the reference takes; the range keeps
        // the projections of the rod's whole range, 0 and 1, off black and white
        RenderSettings base = RenderSettings.builder(1, 1)
                .mode(CompositingMode.MIP)
                .camera(StressVolumes.ALONG_X)
                .ertThreshold(1)
                .projectionEarlyExit(false)
                .valueRange(new ValueRange(-0.5, 1.5))
                .build();
        assertTimeoutPreemptively(
                Duration.ofSeconds(60),
                () -> GLTestContext.get().run(gl -> {
                    assumeTrue(Texture3D.maxSize(gl) >= 2048, "needs 3D textures 2048 wide");
                    GpuAndReference both = new GpuAndReference(gl, rod);
                    try {
                        for (double step : new double[] {1 / 64.0, 1e-7}) {
                            for (CompositingMode mode : CompositingMode.values()) {
                                RenderSettings.Builder b = base.toBuilder()
                                        .step(step)
                                        .mode(mode)
                                        .isoSurfaces(TestTransferFunctions.isoSurfaces());
                                if (!mode.isProjection()) b.transferFunction1D(TestTransferFunctions.colourRamp(1e-3f));
                                RenderComparison c = both.compare(gl, mode.cliName() + ", step " + step, b.build());
                                // one pixel, whose RMSE is its difference: float sums of 65 000 samples may flip its
                                // level
                                System.out.println(c.assertWithin(1, 1));
                                assertEquals(
                                        c.reference().samples(),
                                        both.renderer().statistics(gl).samples(),
                                        c.label());
                            }
                        }
                    } finally {
                        both.dispose(gl);
                    }
                    return null;
                }));
    }

    /** A loop of a shader file: its header (the parenthesized part) and its body. */
    private record Loop(String where, String keyword, String header, String body) {}

    private static final Pattern LOOP = Pattern.compile("\\b(for|while|do)\\b\\s*([({])");
    /**
     * {@code v < r.n}, {@code v < 3}, {@code v <= 1} or {@code v < TF_PIECES}: a counter against the ray's sample
     * count, a constant, or a variant's {@code #define} (upper case, set before compiling).
     */
    private static final Pattern BOUND = Pattern.compile("(\\w+)\\s*(<|<=)\\s*(r\\.n|\\d+|[A-Z][A-Z0-9_]*)");

    @Test
    void everyShaderLoopIsBounded() throws IOException {
        List<Loop> loops = new ArrayList<>();
        try (Stream<Path> files = Files.walk(Path.of("src/main/resources/shaders"))) {
            for (Path f : (Iterable<Path>) files.filter(Files::isRegularFile)::iterator) loops.addAll(loops(f));
        }
        assertFalse(loops.isEmpty(), "found the shaders' loops");
        for (Loop loop : loops) {
            assertTrue(!loop.keyword().equals("do"), loop.where() + ": a do loop has no bound in its header");
            String[] parts = loop.header().split(";", -1);
            String condition = parts[loop.keyword().equals("for") ? 1 : 0];
            String counter = null;
            for (String conjunct : condition.split("&&")) {
                Matcher m = BOUND.matcher(conjunct.strip());
                if (m.matches()) counter = m.group(1);
            }
            assertTrue(
                    counter != null, loop.where() + ": no conjunct bounds the loop by r.n or a constant: " + condition);
            boolean stepsInHeader =
                    loop.keyword().equals("for") && parts[2].strip().equals(counter + "++");
            boolean stepsInBody = loop.keyword().equals("while")
                    && topLevel(loop.body()).contains(counter + "++;")
                    && !loop.body().contains("continue");
            assertTrue(
                    stepsInHeader || stepsInBody, loop.where() + ": " + counter + " does not step once an iteration");
            assertFalse(
                    Pattern.compile("\\b" + counter + "\\s*([-+*/]?=[^=]|--|\\+\\+)")
                            .matcher(
                                    stepsInBody
                                            ? loop.body().replaceFirst(Pattern.quote(counter + "++;"), "")
                                            : loop.body())
                            .find(),
                    loop.where() + ": the body changes the counter " + counter);
        }
        String ray = Files.readString(Path.of("src/main/resources/shaders/raycast/ray.glsl"));
        Matcher n = Pattern.compile("r\\.n\\s*=\\s*([^;]*);").matcher(ray);
        while (n.find()) {
            String value = n.group(1).strip();
            assertTrue(
                    value.equals("0") || value.matches(".*\\bclamp\\(.*\\bmaxSamples\\b.*"),
                    "r.n is set to 0 or clamped to maxSamples, not to " + value);
        }
        System.out.println(loops.size() + " shader loops, each bounded by r.n <= maxSamples or a constant");
    }

    /** The loops of one file, comments removed. */
    private static List<Loop> loops(Path file) throws IOException {
        String text = Files.readString(file).replaceAll("//[^\n]*", "");
        List<Loop> loops = new ArrayList<>();
        Matcher m = LOOP.matcher(text);
        while (m.find()) {
            String where =
                    file.getFileName() + ":" + (text.substring(0, m.start()).split("\n", -1).length);
            int open = m.start(2);
            String header = "", body;
            if (m.group(2).equals("(")) {
                int close = matching(text, open);
                header = text.substring(open + 1, close);
                int start = close + 1;
                while (Character.isWhitespace(text.charAt(start))) start++;
                body = text.charAt(start) == '{'
                        ? text.substring(start + 1, matching(text, start))
                        : text.substring(start, text.indexOf(';', start) + 1);
            } else {
                body = text.substring(open + 1, matching(text, open));
            }
            loops.add(new Loop(where, m.group(1), header, body));
        }
        return loops;
    }

    /** The index of the bracket that closes the one at {@code open}. */
    private static int matching(String text, int open) {
        char o = text.charAt(open), c = o == '(' ? ')' : '}';
        for (int i = open, depth = 0; i < text.length(); i++) {
            if (text.charAt(i) == o) depth++;
            if (text.charAt(i) == c && --depth == 0) return i;
        }
        throw new IllegalArgumentException("unbalanced " + o + " at " + open);
    }

    /** The statements of a loop body outside its nested blocks, so that only unconditional ones remain. */
    private static String topLevel(String body) {
        StringBuilder out = new StringBuilder();
        for (int i = 0, depth = 0; i < body.length(); i++) {
            char ch = body.charAt(i);
            if (ch == '{') depth++;
            if (depth == 0) out.append(ch);
            if (ch == '}') depth--;
        }
        return out.toString();
    }
}
