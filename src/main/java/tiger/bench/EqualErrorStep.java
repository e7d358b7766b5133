package tiger.bench;

import java.util.Map;
import java.util.Optional;

/**
 * The cheapest sampling step whose error is within a bound: the coarsest step of a ladder, since a coarser step
 * takes fewer samples per ray, whose RMSE against the reference is no larger than the bound (a peer's own
 * discretization error, so that the two are compared at equal or lower error).
 */
final class EqualErrorStep {
    /** The step chosen and its error. */
    record Choice(double step, ImageError error) {}

    private EqualErrorStep() {}

    /**
     * The coarsest step of {@code ladder} (step in voxels to its error) whose RMSE is at most {@code bound}, or
     * empty when none is.
     */
    static Optional<Choice> coarsestWithin(Map<Double, ImageError> ladder, double bound) {
        return ladder.entrySet().stream()
                .filter(e -> e.getValue().rmse() <= bound)
                .max(Map.Entry.comparingByKey())
                .map(e -> new Choice(e.getKey(), e.getValue()));
    }
}
