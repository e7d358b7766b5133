package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Rgba;
import tiger.math.Vec3;
import tiger.render.ClipPlane;
import tiger.render.Clipping;
import tiger.render.CompositingMode;
import tiger.render.IsoSurface;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.render.TestTransferFunctions;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/** The progressive view's cheaper settings and when it uses them; GL-free. */
class FrameBudgetTest {
    private static final RenderSettings FULL = RenderSettings.builder(640, 640)
            .transferFunction1D(TestTransferFunctions.ramp1D())
            .build();

    /**
     * Before any frame was measured its cost is unknown (a store just opened may cost seconds a full frame), so the
     * first interactive frame is the cheapest before the pixels thin further: an eighth of each side at the longest
     * step. The next is sized from its time.
     */
    @Test
    void theFirstFrameOfAnUnmeasuredViewIsTheCheapestBeforeThePixelsThin() {
        FrameBudget b = new FrameBudget(50);
        RenderSettings first = b.interactive(FULL);
        assertEquals(80, first.width());
        assertEquals(80, first.height());
        assertEquals(FrameBudget.MAX_STEP_FACTOR * FULL.step(), first.step(), 1e-12);
        b.measured(first, 5); // a tenth of the budget
        assertTrue(b.interactive(FULL).width() > first.width(), "the next frame takes what the budget holds");
    }

    @Test
    void fewerPixelsHoldTheBudget() {
        FrameBudget b = new FrameBudget(50);
        b.measured(FULL, 200); // a full frame took 4 budgets: the side shrinks 4-fold (time as the side, not the area)
        RenderSettings cheap = b.interactive(FULL);
        assertEquals(160, cheap.width());
        assertEquals(cheap.width(), cheap.height());
        assertEquals(FULL.step(), cheap.step(), "the step stays while fewer pixels suffice");
        assertEquals(FULL, cheap.toBuilder().size(640, 640).build(), "nothing else changes");
    }

    @Test
    void thenALongerStep() {
        FrameBudget b = new FrameBudget(50);
        b.measured(FULL, 50 * 8 * 2); // twice what an eighth of the side can hold
        RenderSettings cheap = b.interactive(FULL);
        assertEquals(80, cheap.width(), "an eighth of the side, the smallest");
        assertEquals(4 * FULL.step(), cheap.step(), 1e-12, "time falls as the step's square root");
        b.measured(FULL, 1e9);
        RenderSettings cheapest = b.interactive(FULL);
        assertEquals(FrameBudget.MAX_STEP_FACTOR * FULL.step(), cheapest.step(), 1e-12, "the step grows 8x at most");
        assertEquals(40, cheapest.width(), "then the side shrinks to a sixteenth");
        FrameBudget c = new FrameBudget(50);
        c.measured(cheapest, 35); // at a sixteenth of the side and 8 times the step, 0.7 budgets
        RenderSettings between = c.interactive(FULL);
        assertEquals(FrameBudget.MAX_STEP_FACTOR * FULL.step(), between.step(), 1e-12, "the longest step");
        assertEquals(Math.round(40 / 0.7), between.width(), "and as many pixels as the budget holds");
    }

    /**
     * A cost like llvmpipe's (in proportion to the square root of the rays: sparser rays share fewer texture reads),
     * at the engine's 270 ms a final 640² frame: the interactive frame after a resting final one holds the budget.
     * A model in proportion to the pixels predicted 275² there, which took 2.3 budgets.
     */
    @Test
    void theFirstFrameAfterAFinalOneHoldsTheBudget() {
        FrameBudget b = new FrameBudget(50);
        b.measured(FULL, llvmpipeMs(FULL));
        RenderSettings cheap = b.interactive(FULL);
        assertEquals(1, llvmpipeMs(cheap) / 50, 0.01, cheap.width() + "x" + cheap.height());
    }

    /** The first interactive frame after a final one is given half the budget, with the same cost as above. */
    @Test
    void theFirstFrameOfAnInteractionHasAShareOfTheBudget() {
        FrameBudget b = new FrameBudget(50);
        b.measured(FULL, llvmpipeMs(FULL));
        RenderSettings first = b.firstInteractive(FULL);
        assertEquals(FrameBudget.FIRST_FRAME_SHARE, llvmpipeMs(first) / 50, 0.01, first.width() + "x" + first.height());
        assertTrue(first.width() < b.interactive(FULL).width(), "fewer pixels than the later frames");
    }

    private static double llvmpipeMs(RenderSettings s) {
        return 0.3 * Math.sqrt(s.width() * (double) s.height() / s.step());
    }

    @Test
    void aFrameWithinTheBudgetIsRenderedInFull() {
        FrameBudget b = new FrameBudget(50);
        b.measured(FULL, 30);
        assertSame(FULL, b.interactive(FULL));
    }

    @Test
    void measurementsAreSmoothed() {
        FrameBudget b = new FrameBudget(50);
        b.measured(FULL, 100);
        b.measured(FULL, 300); // the model halfway between: 200 ms for the full frame
        assertEquals(160, b.interactive(FULL).width());
    }

    @Test
    void aRefiningStageOnlyWhereTheFinalFrameIsFarOff() {
        FrameBudget b = new FrameBudget(50);
        assertNull(b.refining(FULL), "no final frame measured yet");
        b.measuredBands(FULL, 320, 50 * 39 / 2.0); // half the rows in 19.5 budgets: the frame takes 39
        assertNull(b.refining(FULL), "39 budgets: the exact image comes soon enough");
        b.measuredBands(FULL, 640, 50 * 41); // smoothed: 40 budgets
        RenderSettings half = b.refining(FULL);
        assertEquals(320, half.width());
        assertEquals(320, half.height());
        assertEquals(FULL.step(), half.step());
    }

    @Test
    void finalBandsTakeOneBudgetEach() {
        FrameBudget b = new FrameBudget(50);
        assertEquals(160, b.tileRows(FULL), "a quarter of the frame before anything was measured");
        // interactive frames only: a 160² one in half a budget predicts the full frame at 2 budgets
        b.measured(FULL.toBuilder().size(160, 160).build(), 25);
        assertEquals(320, b.tileRows(FULL));
        b.measuredBands(FULL, 640, 400); // a final frame's rays in 8 budgets: 80 rows a budget
        assertEquals(80, b.tileRows(FULL), "the final frames' own cost, not the interactive ones'");
        assertEquals(160, b.tileRows(FULL.toBuilder().step(2 * FULL.step()).build()), "twice the step, half the cost");
        b.measuredBands(FULL, 640, 1e7);
        assertEquals(FrameBudget.MIN_TILE_ROWS, b.tileRows(FULL), "a few rows at least");
        FrameBudget fast = new FrameBudget(50);
        fast.measuredBands(FULL, 640, 10);
        assertEquals(640, fast.tileRows(FULL), "the whole frame at most");
    }

    @Test
    void aBadBudgetIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> new FrameBudget(0));
        assertThrows(IllegalArgumentException.class, () -> new FrameBudget(Double.NaN));
    }

    @Test
    void interactionsAreCameraTfStepAndRangeChanges() {
        Volume v = SyntheticVolumes.marschnerLobb(9);
        Mat4 m = Mat4.identity();
        FrameRequest a = new FrameRequest(v, null, null, m, FULL, null, 0);
        assertTrue(new FrameRequest(v, null, null, Mat4.translation(new tiger.math.Vec3(0.1, 0, 0)), FULL, null, 0)
                .isInteractionAfter(a));
        assertTrue(request(
                        v,
                        FULL.toBuilder()
                                .camera(Camera.defaults().withOrbit(10, 0, 2))
                                .build())
                .isInteractionAfter(a));
        assertTrue(request(
                        v,
                        FULL.toBuilder()
                                .transferFunction1D(TestTransferFunctions.curved1D())
                                .step(0.25)
                                .build())
                .isInteractionAfter(a));
        assertFalse(
                request(v, FULL.toBuilder().shading(Shading.DEFAULT).build()).isInteractionAfter(a), "shading is not");
        assertFalse(
                request(
                                v,
                                FULL.toBuilder()
                                        .transferFunction2D(TestTransferFunctions.boundaries2D())
                                        .build())
                        .isInteractionAfter(a),
                "a TF of another kind is not");
        assertFalse(request(SyntheticVolumes.marschnerLobb(9), FULL).isInteractionAfter(a), "another volume is not");
        assertFalse(a.isInteractionAfter(null), "the first frame is not");
    }

    @Test
    void cropAndIsoSurfaceDragsAreInteractions() {
        Volume v = SyntheticVolumes.marschnerLobb(9);
        FrameRequest a = request(v, FULL);
        Clipping cropped = new Clipping(new Vec3(0, 0, 0.3), new Vec3(1, 0.8, 1), List.of());
        assertTrue(request(v, FULL.toBuilder().clipping(cropped).build()).isInteractionAfter(a), "a crop slider");
        assertTrue(
                request(
                                v,
                                FULL.toBuilder()
                                        .clipping(new Clipping(
                                                cropped.cropMin(),
                                                cropped.cropMax(),
                                                List.of(new ClipPlane(new Vec3(0, 0, 1), 0.2))))
                                        .build())
                        .isInteractionAfter(
                                request(v, FULL.toBuilder().clipping(cropped).build())),
                "a clip plane");
        RenderSettings iso = FULL.toBuilder()
                .mode(CompositingMode.ISO)
                .isoSurfaces(List.of(new IsoSurface(0.4, new Rgba(1, 1, 1, 1))))
                .build();
        FrameRequest moved = request(
                v,
                iso.toBuilder()
                        .isoSurfaces(List.of(new IsoSurface(0.45, new Rgba(1, 1, 1, 1))))
                        .build());
        assertTrue(moved.isInteractionAfter(request(v, iso)), "an iso thumb");
        assertFalse(request(v, iso).isInteractionAfter(a), "a scheme switch is not");
    }

    @Test
    void theStageIsDescribed() {
        RenderSettings cheap = FULL.toBuilder().size(320, 320).step(1).build();
        assertEquals(
                "interactive, 25% of the pixels, step x2.0",
                new ViewFrame(null, null, null, FULL, cheap, FrameStage.INTERACTIVE, 1, null).describe());
        assertEquals("final", new ViewFrame(null, null, null, FULL, FULL, FrameStage.FINAL, 1, null).describe());
    }

    private static FrameRequest request(Volume v, RenderSettings s) {
        return new FrameRequest(v, null, null, Mat4.identity(), s, null, 0);
    }
}
