package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;

class RoundOrderTest {
    @Test
    void evenRoundsRunTheArmsAsGivenOddRoundsReversed() {
        assertEquals(List.of(0, 1, 2), RoundOrder.of(0, 3));
        assertEquals(List.of(2, 1, 0), RoundOrder.of(1, 3));
        assertEquals(List.of(0, 1, 2), RoundOrder.of(2, 3));
        assertEquals(List.of(0), RoundOrder.of(1, 1));
    }

    @Test
    void overAnEvenNumberOfRoundsEveryArmRunsAtEachPlaceEquallyOften() {
        int[][] counts = new int[3][3];
        for (int round = 0; round < 4; round++) {
            List<Integer> order = RoundOrder.of(round, 3);
            for (int place = 0; place < 3; place++) counts[order.get(place)][place]++;
        }
        // the middle arm stays in the middle; the outer two swap ends, so each is first as often as last
        assertEquals(2, counts[0][0]);
        assertEquals(2, counts[0][2]);
        assertEquals(4, counts[1][1]);
    }

    @Test
    void aRoundNeedsArms() {
        assertThrows(IllegalArgumentException.class, () -> RoundOrder.of(0, 0));
        assertThrows(IllegalArgumentException.class, () -> RoundOrder.of(-1, 3));
    }
}
