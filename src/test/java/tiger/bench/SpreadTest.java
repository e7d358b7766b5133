package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class SpreadTest {
    @Test
    void quartilesInterpolateBetweenOrderStatisticsAsNumpyDoes() {
        // numpy.percentile([1, 2, 3, 4, 10], [25, 50, 75]) = [2, 3, 4]
        Spread s = Spread.of(new double[] {10, 2, 4, 1, 3});
        assertEquals(5, s.n());
        assertEquals(1, s.min());
        assertEquals(2, s.q1(), 1e-12);
        assertEquals(3, s.median(), 1e-12);
        assertEquals(4, s.q3(), 1e-12);
        assertEquals(10, s.max());
        assertEquals(4, s.mean(), 1e-12);
    }

    @Test
    void evenCountsTakeTheMeanOfTheMiddlePairAndQuartersBetween() {
        // numpy.percentile([1, 2, 3, 4], [25, 50, 75]) = [1.75, 2.5, 3.25]
        Spread s = Spread.of(new double[] {4, 3, 2, 1});
        assertEquals(1.75, s.q1(), 1e-12);
        assertEquals(2.5, s.median(), 1e-12);
        assertEquals(3.25, s.q3(), 1e-12);
    }

    @Test
    void oneValueIsItsOwnSpreadAndNoneIsAnError() {
        Spread s = Spread.of(new double[] {7});
        assertEquals(7, s.q1());
        assertEquals(7, s.q3());
        assertThrows(IllegalArgumentException.class, () -> Spread.of(new double[0]));
    }

    @Test
    void describesMedianAndQuartiles() {
        assertEquals("3.0 [2.0–4.0]", Spread.of(new double[] {1, 2, 3, 4, 10}).describe(1));
    }
}
