package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import tiger.bench.EqualErrorStep.Setting;
import tiger.render.Classification;

class EqualErrorStepTest {
    /** Errors as a ladder measures them: falling with the step, but not strictly (an 8-bit floor). */
    private static Map<Setting, ImageError> ladder() {
        Map<Setting, ImageError> ladder = new LinkedHashMap<>();
        ladder.put(midpoint(0.25), new ImageError(0.20, 3));
        ladder.put(midpoint(0.5), new ImageError(0.30, 4));
        ladder.put(midpoint(1.0), new ImageError(1.10, 9));
        ladder.put(midpoint(0.75), new ImageError(0.49, 6));
        ladder.put(midpoint(2.0), new ImageError(5.40, 40));
        return ladder;
    }

    private static Setting midpoint(double step) {
        return new Setting(Classification.MIDPOINT, step);
    }

    private static Setting pre(double step) {
        return new Setting(Classification.PREINTEGRATED, step);
    }

    private static Setting setting(Map<Setting, ImageError> ladder, double rmse, int max) {
        return EqualErrorStep.cheapestWithin(ladder, new ImageError(rmse, max))
                .orElseThrow()
                .setting();
    }

    private static double step(Map<Setting, ImageError> ladder, double rmse, int max) {
        return setting(ladder, rmse, max).step();
    }

    @Test
    void takesTheCoarsestStepWithinTheBound() {
        EqualErrorStep.Choice c =
                EqualErrorStep.cheapestWithin(ladder(), new ImageError(0.49, 6)).orElseThrow();
        assertEquals(midpoint(0.75), c.setting()); // 0.49 (6) is within 0.49 (6): "no larger than" includes equal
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
        Map<Setting, ImageError> ladder = ladder();
        ladder.put(midpoint(1.5), new ImageError(0.40, 5));
        assertEquals(1.5, step(ladder, 0.45, 6));
    }

    /** Classification × step: a pre-integrated coarser step within the bound wins; at equal step the midpoint rule. */
    @Test
    void preIntegrationCountsByItsStepAndLosesTies() {
        Map<Setting, ImageError> ladder = ladder();
        ladder.put(pre(2.0), new ImageError(0.45, 6));
        ladder.put(pre(0.75), new ImageError(0.30, 4));
        assertEquals(pre(2.0), setting(ladder, 0.49, 6));
        ladder.put(pre(2.0), new ImageError(0.60, 7));
        assertEquals(midpoint(0.75), setting(ladder, 0.49, 6), "at 0.75 both are within: the midpoint rule");
        assertEquals(pre(0.75), setting(ladder, 0.30, 4), "only the pre-integrated 0.75 and the finest are");
    }

    /**
     * The peer study's CThead TF 3 before the ladder had steps between 0.5 and 0.75: pre-integration at 0.75 just
     * over the fixed-point mapper's 0.46 (27) sent the choice back to the midpoint rule at 0.5; a step of 0.67 within
     * it is the cheaper choice, and 0.6 only where 0.67 is over too.
     */
    @Test
    void aStepBetweenTheCoarserOneJustOverTheBoundAndTheFinerOneIsTaken() {
        Map<Setting, ImageError> ladder = ladder();
        ladder.put(pre(0.75), new ImageError(0.47, 31));
        ladder.put(pre(0.67), new ImageError(0.41, 26));
        ladder.put(pre(0.6), new ImageError(0.38, 24));
        assertEquals(pre(0.67), setting(ladder, 0.46, 27));
        assertEquals(pre(0.6), setting(ladder, 0.40, 25));
    }

    @Test
    void noneWhenEveryStepIsLessAccurateThanThePeer() {
        assertTrue(EqualErrorStep.cheapestWithin(ladder(), new ImageError(0.19, 99))
                .isEmpty());
        assertTrue(
                EqualErrorStep.cheapestWithin(ladder(), new ImageError(99, 2)).isEmpty());
    }
}
