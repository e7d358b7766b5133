package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class RaycastVariantTest {
    private static final RenderSettings COMPOSITE = RenderSettings.builder(8, 8)
            .transferFunction1D(TestTransferFunctions.ramp1D()).build();

    @Test
    void theTfsPiecesPadToTheNextCompiledCount() {
        assertEquals(2, RaycastVariant.of(COMPOSITE, false, 1).tfPieces());
        assertEquals(4, RaycastVariant.of(COMPOSITE, false, 3).tfPieces());
        assertEquals(8, RaycastVariant.of(COMPOSITE, false, 5).tfPieces());
        assertEquals("4", RaycastVariant.of(COMPOSITE, false, 3).defines().get("TF_PIECES"));
    }

    @Test
    void tooManyPiecesOrNoneFetchTheTexture() {
        assertEquals(0, RaycastVariant.of(COMPOSITE, false, 0).tfPieces());
        assertEquals(0, RaycastVariant.of(COMPOSITE, false, RaycastVariant.maxPieces() + 1).tfPieces());
        assertFalse(RaycastVariant.of(COMPOSITE, false, 0).defines().containsKey("TF_PIECES"));
    }

    @Test
    void skippingScenesTakeFewerPieces() {
        assertEquals(4, RaycastVariant.of(COMPOSITE, true, RaycastVariant.MAX_PIECES_WHEN_SKIPPING).tfPieces());
        assertEquals(0, RaycastVariant.of(COMPOSITE, true, RaycastVariant.MAX_PIECES_WHEN_SKIPPING + 1).tfPieces());
        assertTrue(RaycastVariant.of(COMPOSITE, true, 3).emptySpaceSkipping());
    }

    @Test
    void projectionsLookTheirTfUpOncePerPixelFromTheTexture() {
        RenderSettings mip = COMPOSITE.toBuilder().mode(CompositingMode.MIP).build();
        assertEquals(0, RaycastVariant.of(mip, false, 3).tfPieces());
    }
}
