package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class PeerRoundTest {
    private static PeerRound round(boolean equalError, double tiger, double gpu, double fixed) {
        return new PeerRound("engine TF 1", 2, "fixed, gpu, Tiger", 0.75, equalError, tiger, gpu, fixed);
    }

    @Test
    void ratiosArePeerTimeOverTigerTime() {
        PeerRound r = round(true, 50, 260, 60);
        assertEquals(1.2, r.fixedRatio(), 1e-12);
        assertEquals(5.2, r.gpuRatio(), 1e-12);
    }

    @Test
    void theGoalNeedsBothRatiosAtTheirThresholdAndEqualError() {
        assertTrue(round(true, 50, 200, 100).meetsGoal()); // exactly 4× and 2×
        assertFalse(round(true, 50, 199, 100).meetsGoal());
        assertFalse(round(true, 50, 200, 99).meetsGoal());
        assertFalse(round(false, 10, 1000, 1000).meetsGoal()); // fast, but less accurate than the peer
    }

    @Test
    void theTableHasOneRowPerRoundWithItsRatiosAndShortfallsNameTheRounds() {
        List<PeerRound> rounds = List.of(round(true, 50, 260, 60), round(true, 20, 260, 60), round(false, 20, 260, 60));
        Table table = PeerRound.table(rounds);
        assertEquals(3, table.rowCount());
        String csv = table.csv();
        assertTrue(csv.contains("engine TF 1,2,\"fixed, gpu, Tiger\",0.75,50.0,260.0,60.0,1.20,5.20,no"), csv);
        assertTrue(csv.contains(",20.0,260.0,60.0,3.00,13.00,yes"), csv);
        assertTrue(csv.contains("0.75 (above the fixed mapper's error)"), csv);
        assertEquals(
                List.of(
                        "engine TF 1 round 2 (fixed 1.20×, GPU 5.20×)",
                        "engine TF 1 round 2 (fixed 3.00×, GPU 13.00×, not at equal error)"),
                PeerRound.shortfalls(rounds));
    }
}
