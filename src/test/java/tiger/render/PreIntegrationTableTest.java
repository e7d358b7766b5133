package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import tiger.math.Rgba;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/** The pre-integration table against closed forms, against itself at finer resolution, and its exact zeros. */
class PreIntegrationTableTest {
    private static final TransferFunctionImage BAND =
            TransferFunctionPresets.middleBand().bake(256);

    /** A constant TF makes every piece a constant one: {@code A = 1 − (1 − α)^(r·s)} and colour c, to rounding. */
    @Test
    void aConstantTransferFunctionIsExactAtEveryLength() {
        long start = System.nanoTime();
        PreIntegrationTable.of(BAND, 1);
        System.out.printf(
                "a %d² table of the band: %.0f ms%n",
                PreIntegrationTable.DEFAULT_SIZE, (System.nanoTime() - start) / 1e6);
        PreIntegrationTable t = PreIntegrationTable.of(TestTransferFunctions.constant(0.2f, 0.5f, 0.9f, 0.3f), 1.5);
        Random random = new Random(1);
        for (int i = 0; i < 200; i++) {
            double f = random.nextDouble(), b = random.nextDouble(), r = 0.2 + 0.8 * random.nextDouble();
            Rgba p = t.piece(f, b, r);
            assertEquals(1 - Math.pow(1 - 0.3f, 1.5 * r), p.a(), 1e-12);
            assertEquals(0.2f, p.r(), 1e-12);
            assertEquals(0.9f, p.b(), 1e-12);
        }
    }

    /**
     * With one colour and a band of opacity, {@code A = 1 − e^(−s·mean τ)} over the piece's values, {@code τ = −ln(1 −
     * α)} averaged here by Simpson's rule on 20 000 intervals, and the colour is that colour whatever the attenuation
     * within the piece. Bound 2e-4 in opacity at the nodes: the table's midpoint cells err by about
     * {@code h²/24·τ''}, largest on the band's edges.
     */
    @Test
    void aBandOfOneColourHasTheClosedFormOpacity() {
        float[] texels = BAND.texels().clone();
        for (int i = 0; i < texels.length; i += 4) {
            texels[i] = 0.9f;
            texels[i + 1] = 0.45f;
            texels[i + 2] = 0.3f;
        }
        TransferFunctionImage tf = TransferFunctionImage.fromRgba(BAND.width(), BAND.height(), texels);
        double s = 2;
        PreIntegrationTable t = new PreIntegrationTable(tf, s, 64);
        double worst = 0;
        for (int f = 0; f < 64; f += 3) {
            for (int b = 0; b < 64; b += 5) {
                double vf = f / 63.0, vb = b / 63.0;
                Rgba p = t.piece(vf, vb, 1);
                double exact = 1 - Math.exp(-s * meanDepth(tf, vf, vb));
                worst = Math.max(worst, Math.abs(p.a() - exact));
                if (p.a() > 0) assertEquals(0.45f, p.g(), 1e-12);
            }
        }
        System.out.printf("band of one colour, 64 nodes, step 2: largest opacity error %.2e%n", worst);
        assertTrue(worst < 2e-4, "largest opacity error " + worst);
    }

    private static double meanDepth(TransferFunctionImage tf, double from, double to) {
        if (from == to) return -Math.log1p(-tf.lookup1D(from).a());
        int n = 20_000;
        double h = (to - from) / n, sum = 0;
        for (int i = 0; i <= n; i++) {
            double w = i == 0 || i == n ? 1 : i % 2 == 1 ? 4 : 2;
            sum += w * -Math.log1p(-tf.lookup1D(from + i * h).a());
        }
        return sum * h / 3 / (to - from);
    }

    /**
     * A ray's pieces are {@code Δ' = r·Δ} long, {@code r ∈ (1 − 1/n, 1]}; the table keeps its colour and scales its
     * opacity. Measured against a table integrated at {@code r·Δ} itself, in premultiplied colour and opacity on the
     * band's nodes, at step 2: 0.61/255 at r = 0.5, 0.37 at 0.75, 0.16 at 0.9, so about {@code (1 − r)·1.2/255},
     * bounded by {@code (1 − r)·2/255}. A ray of two or more pieces has {@code r > 1/2}.
     */
    @Test
    void scalingToAShorterPieceApproximatesIntegratingIt() {
        PreIntegrationTable t = new PreIntegrationTable(BAND, 2, 128);
        StringBuilder report = new StringBuilder();
        for (double r : new double[] {0.5, 0.75, 0.9}) {
            PreIntegrationTable direct = new PreIntegrationTable(BAND, 2 * r, 128);
            double worst = 0;
            for (int f = 0; f < 128; f++) {
                for (int b = 0; b < 128; b++) {
                    Rgba scaled = t.piece(f / 127.0, b / 127.0, r), exact = direct.piece(f / 127.0, b / 127.0, 1);
                    worst = Math.max(worst, Math.abs(scaled.a() - exact.a()));
                    worst = Math.max(worst, Math.abs(scaled.r() * scaled.a() - exact.r() * exact.a()));
                    worst = Math.max(worst, Math.abs(scaled.b() * scaled.a() - exact.b() * exact.a()));
                }
            }
            report.append(String.format(" r %.2f: %.3f/255", r, 255 * worst));
            assertTrue(worst < (1 - r) * 2 / 255, "ratio " + r + ": " + 255 * worst + "/255");
        }
        System.out.println("scaled against integrated at r·Δ, largest difference:" + report);
    }

    /**
     * Nodes per axis against 512 of them, at 4000 random value pairs: how the table's size trades accuracy. The
     * default's bound, 0.5/255, holds what was measured (0.33/255 against 1024 nodes).
     */
    @Test
    void largerTablesConverge() {
        PreIntegrationTable fine = new PreIntegrationTable(BAND, 1, 512);
        StringBuilder report = new StringBuilder();
        double previous = Double.POSITIVE_INFINITY;
        for (int size : new int[] {64, 128, 256}) {
            PreIntegrationTable t = new PreIntegrationTable(BAND, 1, size);
            Random random = new Random(2);
            double worst = 0;
            for (int i = 0; i < 4000; i++) {
                double f = random.nextDouble(), b = random.nextDouble();
                Rgba p = t.piece(f, b, 1), q = fine.piece(f, b, 1);
                worst = Math.max(worst, Math.abs(p.a() - q.a()));
                worst = Math.max(worst, Math.abs(p.r() * p.a() - q.r() * q.a()));
            }
            report.append(String.format(" %d: %.3f/255", size, 255 * worst));
            assertTrue(worst < previous, size + " nodes are no better than fewer");
            previous = worst;
        }
        System.out.println("against 512 nodes, largest difference:" + report);
        assertTrue(previous < 0.5 / 255, "the default size's largest difference " + 255 * previous + "/255");
    }

    /** Where the TF is clear on every value between a piece's ends, the piece adds exactly nothing: skipping relies on it. */
    @Test
    void aPieceOfClearValuesIsExactlyZero() {
        PreIntegrationTable t =
                PreIntegrationTable.of(TransferFunctionPresets.highBand().bake(256), 0.5);
        double clearBelow = t.nodeBelow(0.76 - 1.5 / 256); // the band's first opaque texel blends from here up
        Random random = new Random(3);
        for (int i = 0; i < 1000; i++) {
            double f = random.nextDouble() * clearBelow, b = random.nextDouble() * clearBelow;
            assertEquals(new Rgba(0, 0, 0, 0), t.piece(f, b, random.nextDouble()));
        }
        assertTrue(t.piece(0, 0.9, 1).a() > 0, "a piece across the band is not clear");
    }

    /**
     * Pre-integration's pieces are the table's {@code Δ} long, so their count cannot be clamped: a step that could cut
     * a ray into more than the reference's 65 000 pieces is refused, by the reference as by the GPU, naming the finest
     * step the volume allows (a 64³ cube's diagonal is 110.9 voxels: 0.0018).
     */
    @Test
    void aStepTooFineForTheBoundOnPiecesIsRefusedNamingTheFinestOne() {
        Volume cube = SyntheticVolumes.constant(64, 64, 64, 0);
        RenderSettings tooFine = RenderSettings.builder(2, 2)
                .transferFunction1D(BAND)
                .step(0.001)
                .classification(Classification.PREINTEGRATED)
                .build();
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> new ReferenceRenderer(cube).render(tooFine));
        assertTrue(e.getMessage().contains("use --step 0.0018 or more, or --classification midpoint"), e.getMessage());
        PreIntegrationTable.requireFewEnoughPieces(VolumeBox.of(cube), 0.0018);
    }
}
