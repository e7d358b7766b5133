package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/**
 * A TF table's identity, which the renderer reads every frame to know whether to upload it again, and the bounds of
 * a table given in code (sizes, the texel limit, values in [0, 1] with both ends allowed).
 */
class TransferFunctionImageIdentityTest {
    private static float[] table(int texels, float value) {
        float[] t = new float[4 * texels];
        java.util.Arrays.fill(t, value);
        return t;
    }

    @Test
    void equalTablesAreEqualAndAnyDifferenceTells() {
        TransferFunctionImage a = TransferFunctionImage.fromRgba(2, 2, table(4, 0.5f));
        TransferFunctionImage same = TransferFunctionImage.fromRgba(2, 2, table(4, 0.5f));
        assertEquals(a, same);
        assertEquals(a.hashCode(), same.hashCode());
        assertEquals(a, a);
        float[] one = table(4, 0.5f);
        one[15] = 0.25f;
        assertNotEquals(a, TransferFunctionImage.fromRgba(2, 2, one), "one value differs");
        assertNotEquals(a, TransferFunctionImage.fromRgba(4, 1, table(4, 0.5f)), "same texels, other shape");
        assertNotEquals(a, TransferFunctionImage.fromRgba(1, 4, table(4, 0.5f)));
        assertNotEquals(
                a.hashCode(),
                TransferFunctionImage.fromRgba(4, 1, table(4, 0.5f)).hashCode());
        assertNotEquals(a.hashCode(), TransferFunctionImage.fromRgba(2, 2, one).hashCode());
        assertNotEquals(a, "not a table");
    }

    @Test
    void tablesGivenInCodeAreChecked() {
        TransferFunctionImage.fromRgba(1, 1, new float[] {0, 1, 0, 1});
        assertThrows(IllegalArgumentException.class, () -> TransferFunctionImage.fromRgba(0, 1, new float[0]));
        assertThrows(IllegalArgumentException.class, () -> TransferFunctionImage.fromRgba(1, 0, new float[0]));
        assertThrows(IllegalArgumentException.class, () -> TransferFunctionImage.fromRgba(1, 1, new float[3]));
        assertThrows(IllegalArgumentException.class, () -> TransferFunctionImage.fromRgba(1, 1, new float[5]));
        assertThrows(
                IllegalArgumentException.class,
                () -> TransferFunctionImage.fromRgba(1, 1, new float[] {0, 0, 0, 1.0001f}));
        assertThrows(
                IllegalArgumentException.class,
                () -> TransferFunctionImage.fromRgba(1, 1, new float[] {-0.0001f, 0, 0, 1}));
        assertThrows(
                IllegalArgumentException.class,
                () -> TransferFunctionImage.fromRgba(1, 1, new float[] {Float.NaN, 0, 0, 1}));
        assertThrows(
                IllegalArgumentException.class,
                () -> TransferFunctionImage.fromRgba((1 << 12) + 1, 1 << 12, new float[4]),
                "past the texel limit, refused before the table is read");
    }
}
