package tiger.bench;

import java.util.Map;
import java.util.Optional;

/**
 * The cheapest sampling step whose error is within a bound: the coarsest step of a ladder, since a coarser step
 * takes fewer samples per ray, whose error against the reference is no larger than the bound (a peer's own
 * discretization error) in both of the contract's measures, RMSE and maximum, so that a step with a low RMSE but
 * larger artefacts than the peer's does not count as equal error.
 */
final class EqualErrorStep {
    /** The step chosen and its error. */
    record Choice(double step, ImageError error) {}

    private EqualErrorStep() {}

    /**
     * The coarsest step of {@code ladder} (step in voxels to its error) whose RMSE and maximum are at most
     * {@code bound}'s, or empty when none is.
     */
    static Optional<Choice> coarsestWithin(Map<Double, ImageError> ladder, ImageError bound) {
        return ladder.entrySet().stream()
                .filter(e -> e.getValue().rmse() <= bound.rmse() && e.getValue().max() <= bound.max())
                .max(Map.Entry.comparingByKey())
                .map(e -> new Choice(e.getKey(), e.getValue()));
    }
}
