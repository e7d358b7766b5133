package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.apache.commons.math3.stat.inference.TTest;
import org.junit.jupiter.api.Test;

class PairedTestTest {
    private static final double[] FTB = {30.1, 27.5, 35.0, 31.2, 29.9, 33.3};
    private static final double[] BTF = {47.8, 46.0, 50.2, 45.1, 49.9, 48.0};

    @Test
    void agreesWithCommonsMathAndTheTextbookInterval() {
        PairedTest t = PairedTest.of(FTB, BTF);
        assertEquals(new TTest().pairedTTest(FTB, BTF), t.p(), 1e-12);
        assertEquals(new TTest().pairedT(FTB, BTF), t.t(), 1e-12);
        double[] d = new double[FTB.length];
        double mean = 0;
        for (int i = 0; i < d.length; i++) mean += (d[i] = FTB[i] - BTF[i]) / d.length;
        double ss = 0;
        for (double x : d) ss += (x - mean) * (x - mean);
        double half = 2.570581835636314 * Math.sqrt(ss / (d.length - 1) / d.length); // t(0.975, 5 dof)
        assertEquals(mean, t.meanDifference(), 1e-12);
        assertEquals(mean - half, t.low(), 1e-9);
        assertEquals(mean + half, t.high(), 1e-9);
        assertTrue(t.significant());
    }

    @Test
    void noDifferenceIsNotSignificant() {
        double[] a = {1, 2, 3, 4}, b = {1.1, 1.9, 3.2, 3.8};
        PairedTest t = PairedTest.of(a, b);
        assertFalse(t.significant());
        assertTrue(t.low() < 0 && t.high() > 0);
    }

    @Test
    void aConstantDifferenceHasAZeroWidthInterval() {
        PairedTest t = PairedTest.of(new double[] {3, 4, 5}, new double[] {1, 2, 3});
        assertEquals(2, t.meanDifference());
        assertEquals(2, t.low());
        assertEquals(2, t.high());
        assertEquals(0, t.p());
        PairedTest same = PairedTest.of(new double[] {3, 4}, new double[] {3, 4});
        assertEquals(1, same.p());
        assertFalse(same.significant());
    }

    @Test
    void needsTwoPairsOfEqualLength() {
        assertThrows(IllegalArgumentException.class, () -> PairedTest.of(new double[] {1}, new double[] {2}));
        assertThrows(IllegalArgumentException.class, () -> PairedTest.of(new double[] {1, 2}, new double[] {2}));
    }
}
