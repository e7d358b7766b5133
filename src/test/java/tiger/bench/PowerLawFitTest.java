package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class PowerLawFitTest {
    @Test
    void recoversExponentAndCoefficientOfAnExactPowerLaw() {
        double[] x = {128 * 128, 256 * 256, 512 * 512, 1024 * 1024};
        double[] y = new double[x.length];
        for (int i = 0; i < x.length; i++) y[i] = 0.002 * Math.pow(x[i], 0.9);
        PowerLawFit fit = PowerLawFit.of(x, y);
        assertEquals(0.9, fit.exponent(), 1e-12);
        assertEquals(0.002, fit.coefficient(), 1e-12);
        assertEquals(1, fit.r2(), 1e-12);
        assertEquals(y[2], fit.at(x[2]), 1e-9);
    }

    @Test
    void refusesNonPositiveValuesAndTooFewPoints() {
        assertThrows(IllegalArgumentException.class, () -> PowerLawFit.of(new double[] {1, 2}, new double[] {0, 1}));
        assertThrows(IllegalArgumentException.class, () -> PowerLawFit.of(new double[] {1}, new double[] {1}));
    }
}
