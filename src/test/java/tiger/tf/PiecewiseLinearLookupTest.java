package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import tiger.math.Rgba;

class PiecewiseLinearLookupTest {
    /** The tolerance the pieces promise, plus float rounding of the table's texels. */
    private static final double CLOSE = PiecewiseLinearLookup.TOLERANCE + 1e-7;

    private static ControlPoint point(double position, double r, double g, double b, double a) {
        return new ControlPoint(position, new Rgba(r, g, b, a));
    }

    /** The pieces' lookup against the table's at many values, the ends and beyond them included. */
    private static void assertSameLookup(TransferFunctionImage table, PiecewiseLinearLookup pieces) {
        Random random = new Random(7);
        for (int i = 0; i < 20_000; i++) {
            double v = i < 4 ? new double[] {-0.5, 0, 1, 1.5}[i] : random.nextDouble() * 1.2 - 0.1;
            Rgba expected = table.lookup1D(v), actual = pieces.lookup(v);
            assertEquals(expected.r(), actual.r(), CLOSE, "r at " + v);
            assertEquals(expected.g(), actual.g(), CLOSE, "g at " + v);
            assertEquals(expected.b(), actual.b(), CLOSE, "b at " + v);
            assertEquals(expected.a(), actual.a(), CLOSE, "a at " + v);
        }
    }

    @Test
    void aRampBetweenControlPointsNeedsTwoPiecesPerInnerPointAndLeavesFlatOnesOut() {
        // clear up to 0.3 (flat, left out), a ramp to 0.6, then constant: the knot at 0.6 falls between texel
        // centres, so the centres on either side of it make a short piece of its own
        TransferFunctionImage table = TransferFunction1D.of(
                        point(0.3, 0, 0, 0, 0), point(0.6, 1, 0.5, 0.25, 0.8), point(1, 1, 0.5, 0.25, 0.8))
                .bake(256);
        PiecewiseLinearLookup pieces = PiecewiseLinearLookup.of(table, 8).orElseThrow();
        assertEquals(3, pieces.pieces(), "the ramp, the short piece over 0.6's knot, and the one before 0.3's");
        assertSameLookup(table, pieces);
    }

    @Test
    void thePresetsThatAreLinearPiecesMatchTheirTables() {
        for (TransferFunction1D tf : new TransferFunction1D[] {
            TransferFunctionPresets.darkRampToWhite(),
            TransferFunctionPresets.highBand(),
            TransferFunctionPresets.middleBand(),
            TransferFunctionPresets.industrialCt()
        }) {
            for (int width : new int[] {2, 17, 256, 4096}) {
                TransferFunctionImage table = tf.bake(width);
                assertSameLookup(table, PiecewiseLinearLookup.of(table, width).orElseThrow());
            }
        }
    }

    @Test
    void aConstantTableIsItsStartAlone() {
        float[] rgba = new float[64 * 4];
        for (int i = 0; i < rgba.length; i += 4) {
            rgba[i] = 0.25f;
            rgba[i + 3] = 0.5f;
        }
        TransferFunctionImage table = TransferFunctionImage.fromRgba(64, 1, rgba);
        PiecewiseLinearLookup pieces = PiecewiseLinearLookup.of(table, 2).orElseThrow();
        assertEquals(0, pieces.pieces());
        assertSameLookup(table, pieces);
    }

    @Test
    void aQuantizedOrNoisyTableNeedsTooManyPieces() {
        // an 8-bit ramp is a staircase at the texels: no run of three centres is on one line
        float[] rgba = new float[256 * 4];
        Random random = new Random(3);
        for (int x = 0; x < 256; x++) {
            rgba[4 * x + 3] = Math.round(x * 0.7) / 255f;
            rgba[4 * x] = random.nextFloat();
        }
        TransferFunctionImage table = TransferFunctionImage.fromRgba(256, 1, rgba);
        assertTrue(PiecewiseLinearLookup.of(table, 4).isEmpty());
        PiecewiseLinearLookup all = PiecewiseLinearLookup.of(table, 255).orElseThrow();
        assertSameLookup(table, all);
    }

    @Test
    void aTableWiderThanTheSearchIsNotSearched() {
        TransferFunctionImage table =
                TransferFunctionPresets.darkRampToWhite().bake(PiecewiseLinearLookup.MAX_WIDTH + 1);
        assertTrue(PiecewiseLinearLookup.of(table, 8).isEmpty());
    }

    @Test
    void aSingleTexelIsConstant() {
        TransferFunctionImage table = TransferFunctionImage.fromRgba(1, 1, new float[] {0.1f, 0.2f, 0.3f, 0.4f});
        PiecewiseLinearLookup pieces = PiecewiseLinearLookup.of(table, 1).orElseThrow();
        assertEquals(0, pieces.pieces());
        assertSameLookup(table, pieces);
    }
}
