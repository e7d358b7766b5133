package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;

class EqualErrorStepTest {
    /** Errors as a ladder measures them: falling with the step, but not strictly (an 8-bit floor). */
    private static Map<Double, ImageError> ladder() {
        Map<Double, ImageError> ladder = new LinkedHashMap<>();
        ladder.put(0.25, new ImageError(0.20, 3));
        ladder.put(0.5, new ImageError(0.30, 4));
        ladder.put(1.0, new ImageError(1.10, 9));
        ladder.put(0.75, new ImageError(0.49, 6));
        ladder.put(2.0, new ImageError(5.40, 40));
        return ladder;
    }

    private static double step(Map<Double, ImageError> ladder, double rmse, int max) {
        return EqualErrorStep.coarsestWithin(ladder, new ImageError(rmse, max))
                .orElseThrow()
                .step();
    }

    @Test
    void takesTheCoarsestStepWithinTheBound() {
        EqualErrorStep.Choice c =
                EqualErrorStep.coarsestWithin(ladder(), new ImageError(0.49, 6)).orElseThrow();
        assertEquals(0.75, c.step()); // 0.49 (6) is within 0.49 (6): "no larger than" includes equal
        assertEquals(new ImageError(0.49, 6), c.error());
        assertEquals(2.0, step(ladder(), 6, 40));
        assertEquals(0.25, step(ladder(), 0.25, 3));
    }

    @Test
    void aStepWithinTheRmseButWithLargerArtefactsThanThePeerIsNotEqualError() {
        // step 1 is within the RMSE but its max is 9 against the peer's 8; step 0.75 is within both
        assertEquals(0.75, step(ladder(), 1.2, 8));
    }

    @Test
    void aCoarseStepThatHappensToBeAccurateIsTakenEvenAboveAWorseFinerOne() {
        Map<Double, ImageError> ladder = ladder();
        ladder.put(1.5, new ImageError(0.40, 5));
        assertEquals(1.5, step(ladder, 0.45, 6));
    }

    @Test
    void noneWhenEveryStepIsLessAccurateThanThePeer() {
        assertTrue(EqualErrorStep.coarsestWithin(ladder(), new ImageError(0.19, 99))
                .isEmpty());
        assertTrue(
                EqualErrorStep.coarsestWithin(ladder(), new ImageError(99, 2)).isEmpty());
    }
}
