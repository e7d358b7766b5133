package tiger.bench;

import java.util.ArrayList;
import java.util.List;

/**
 * The order in which the arms of a comparison run in each round: as given in even rounds, reversed in odd ones,
 * so that a machine that drifts during a round (others' jobs, clocks) slows the first and the last arms alike
 * over the rounds.
 */
final class RoundOrder {
    private RoundOrder() {}

    /** The arm indices {@code 0 … arms − 1} in the order round {@code round} (from 0) runs them. */
    static List<Integer> of(int round, int arms) {
        if (round < 0 || arms < 1) {
            throw new IllegalArgumentException("need round ≥ 0 and arms ≥ 1, got " + round + ", " + arms);
        }
        List<Integer> order = new ArrayList<>(arms);
        for (int i = 0; i < arms; i++) order.add(round % 2 == 0 ? i : arms - 1 - i);
        return order;
    }
}
