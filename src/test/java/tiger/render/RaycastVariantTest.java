package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.core.ShaderSource;
import tiger.math.Vec3;

class RaycastVariantTest {
    private static final RenderSettings COMPOSITE = RenderSettings.builder(8, 8)
            .transferFunction1D(TestTransferFunctions.ramp1D())
            .build();

    @Test
    void theTfsPiecesPadToTheNextCompiledCount() {
        assertEquals(2, RaycastVariant.of(COMPOSITE, false, 1, false).tfPieces());
        assertEquals(4, RaycastVariant.of(COMPOSITE, false, 3, false).tfPieces());
        assertEquals(8, RaycastVariant.of(COMPOSITE, false, 5, false).tfPieces());
        assertEquals(
                "4", RaycastVariant.of(COMPOSITE, false, 3, false).defines().get("TF_PIECES"));
    }

    @Test
    void tooManyPiecesOrNoneFetchTheTexture() {
        assertEquals(0, RaycastVariant.of(COMPOSITE, false, 0, false).tfPieces());
        assertEquals(
                0,
                RaycastVariant.of(COMPOSITE, false, RaycastVariant.maxPieces() + 1, false)
                        .tfPieces());
        assertFalse(RaycastVariant.of(COMPOSITE, false, 0, false).defines().containsKey("TF_PIECES"));
    }

    @Test
    void skippingScenesTakeFewerPieces() {
        assertEquals(
                4,
                RaycastVariant.of(COMPOSITE, true, RaycastVariant.MAX_PIECES_WHEN_SKIPPING, false)
                        .tfPieces());
        assertEquals(
                0,
                RaycastVariant.of(COMPOSITE, true, RaycastVariant.MAX_PIECES_WHEN_SKIPPING + 1, false)
                        .tfPieces());
        assertTrue(RaycastVariant.of(COMPOSITE, true, 3, false).emptySpaceSkipping());
    }

    @Test
    void projectionsLookTheirTfUpOncePerPixelFromTheTexture() {
        RenderSettings mip = COMPOSITE.toBuilder().mode(CompositingMode.MIP).build();
        assertEquals(0, RaycastVariant.of(mip, false, 3, false).tfPieces());
    }

    /** A pre-integrated composite reads its table, never the TF's pieces; the midpoint rule's variant is unchanged. */
    @Test
    void preIntegrationDefinesItsPieceAndTakesNoTfPieces() {
        RenderSettings pre = COMPOSITE.toBuilder()
                .classification(Classification.PREINTEGRATED)
                .build();
        RaycastVariant v = RaycastVariant.of(pre, true, 3, false);
        assertEquals("1", v.defines().get("PREINTEGRATED"));
        assertEquals(0, v.tfPieces());
        assertTrue(v.emptySpaceSkipping());
        assertFalse(RaycastVariant.of(COMPOSITE, true, 3, false).defines().containsKey("PREINTEGRATED"));
    }

    /** Each scheme is its compositing file in the one ray loop, and the loop compiles it in (a new scheme adds only that). */
    @Test
    void everySchemeBringsItsCompositingFunctionsToTheOneLoop() {
        for (CompositingMode mode : CompositingMode.values()) {
            RenderSettings s = COMPOSITE.toBuilder()
                    .mode(mode)
                    .transferFunction1D(mode.isProjection() ? null : TestTransferFunctions.ramp1D())
                    .isoSurfaces(TestTransferFunctions.isoSurfaces())
                    .build();
            RaycastVariant v = RaycastVariant.of(s, false, 0, false);
            assertEquals("raycast/raycast.frag", v.fragmentShader());
            String text = ShaderSource.load(v.fragmentShader(), "", v.defines()).text();
            for (String function : new String[] {
                "initComposite()",
                "void addSample(",
                "bool compositeDone(",
                "vec4 finishComposite(",
                "const int walkStep"
            }) {
                assertTrue(text.contains(function), mode + " defines " + function);
            }
        }
    }

    /**
     * MIP and MinIP leap with their own bound when skipping is on, AIP (which needs every sample) never; the other
     * schemes skip empty space as before, without the projections' code.
     */
    @Test
    void onlyTheExtremeProjectionsLeapOverValues() {
        for (CompositingMode mode : CompositingMode.values()) {
            RenderSettings s = COMPOSITE.toBuilder()
                    .mode(mode)
                    .isoSurfaces(TestTransferFunctions.isoSurfaces())
                    .build();
            RaycastVariant v = RaycastVariant.of(s, true, 0, false);
            boolean extreme = mode == CompositingMode.MIP || mode == CompositingMode.MINIP;
            assertEquals(extreme, v.defines().containsKey("PROJECTION_LEAPS"), mode + " leaps over values");
            assertEquals(mode != CompositingMode.AIP, v.emptySpaceSkipping(), mode + " skips");
        }
    }

    @Test
    void theStatisticsTargetIsWrittenOnlyWhenCounted() {
        RaycastVariant plain = RaycastVariant.of(COMPOSITE, false, 0, false);
        assertFalse(plain.defines().containsKey("RAY_STATISTICS"));
        assertTrue(plain.withRendererInputs(false, true, false).defines().containsKey("RAY_STATISTICS"));
    }

    @Test
    void clipPlanesCompileTheirCodeOnlyWhenThereAreAny() {
        assertFalse(RaycastVariant.of(COMPOSITE, false, 0, false).defines().containsKey("CLIP_PLANES"));
        RenderSettings clipped = COMPOSITE.toBuilder()
                .clipping(Clipping.NONE.withPlanes(List.of(new ClipPlane(new Vec3(0, 0, 1), 0))))
                .build();
        assertEquals(
                Integer.toString(Clipping.MAX_PLANES),
                RaycastVariant.of(clipped, false, 0, false).defines().get("CLIP_PLANES"));
        RenderSettings cropped = COMPOSITE.toBuilder()
                .clipping(Clipping.NONE.withCrop(Vec3.ZERO, new Vec3(1, 1, 0.5)))
                .build();
        assertEquals(
                RaycastVariant.of(COMPOSITE, false, 0, false),
                RaycastVariant.of(cropped, false, 0, false),
                "a crop box is uniforms only");
    }

    @Test
    void onlyAVolumePlacedByItsAffineCompilesTheMapToTheWorld() {
        assertFalse(RaycastVariant.of(COMPOSITE, false, 0, false).defines().containsKey("ORIENTED"));
        assertEquals("1", RaycastVariant.of(COMPOSITE, false, 0, true).defines().get("ORIENTED"));
    }
}
