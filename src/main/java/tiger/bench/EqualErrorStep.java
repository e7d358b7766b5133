package tiger.bench;

import java.util.Comparator;
import java.util.Map;
import java.util.Optional;
import tiger.render.Classification;

/**
 * The cheapest setting, a classification at a sampling step, whose error is within a bound: the coarsest step of a
 * ladder, since a coarser step takes fewer samples per ray, and at equal step the midpoint rule, whose sample reads
 * the TF where a pre-integrated piece reads its table; only settings whose error against the reference is no larger
 * than the bound (a peer's own discretization error) in both of the contract's measures, RMSE and maximum, count,
 * so that a setting with a low RMSE but larger artefacts than the peer's does not count as equal error.
 */
final class EqualErrorStep {
    /** One point of the ladder: a classification at a step in voxels. */
    record Setting(Classification classification, double step) {
        /** {@return e.g. {@code preintegrated 2.0}} */
        String label() {
            return classification.cliName() + " " + step;
        }
    }

    /** The setting chosen and its error. */
    record Choice(Setting setting, ImageError error) {}

    /** Cheaper first: the coarser step, then the midpoint rule. */
    private static final Comparator<Setting> CHEAPER_FIRST = Comparator.comparingDouble(Setting::step)
            .reversed()
            .thenComparing(s -> s.classification() != Classification.MIDPOINT);

    private EqualErrorStep() {}

    /**
     * The cheapest setting of {@code ladder} (setting to its error) whose RMSE and maximum are at most
     * {@code bound}'s, or empty when none is.
     */
    static Optional<Choice> cheapestWithin(Map<Setting, ImageError> ladder, ImageError bound) {
        return ladder.entrySet().stream()
                .filter(e -> e.getValue().rmse() <= bound.rmse() && e.getValue().max() <= bound.max())
                .min(Map.Entry.comparingByKey(CHEAPER_FIRST))
                .map(e -> new Choice(e.getKey(), e.getValue()));
    }
}
