package tiger.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.CancellationException;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

/** The precomputed gradients against values worked out by hand and against a direct evaluation of the contract. */
class GradientVolumeTest {
    private static final int X = 0, Y = 1, Z = 2, MAGNITUDE = 3;
    private static final int ZERO = 0, FULL = 32767, HALF = 16384; // round(32767 / 2)

    @Test
    void rampAlongXByHand() {
        // raw values 0, 1, 2 along x, normalized by their range [0, 2] to 0, 0.5, 1
        Volume ramp = TestVolumes.of(3, 2, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2);
        GradientVolume g = GradientVolume.compute(ramp, ValueRange.of(ramp));
        // interior: (1 - 0)/2 = 0.5; at the clamped edges: (0.5 - 0)/2 = (1 - 0.5)/2 = 0.25
        assertEquals(0.5, g.gmax(), 1e-12);
        for (int j = 0; j < 2; j++) {
            for (int k = 0; k < 2; k++) {
                assertTexel(g, 1, j, k, FULL, ZERO, ZERO, FULL);
                assertTexel(g, 0, j, k, HALF, ZERO, ZERO, HALF);
                assertTexel(g, 2, j, k, HALF, ZERO, ZERO, HALF);
            }
        }
    }

    @Test
    void diagonalDirectionByHand() {
        // v = (i + j)/2 on a 2x2x1 grid: every voxel's clamped differences are g = (0.25, 0.25, 0)
        Volume v = TestVolumes.of(2, 2, 1, 0, 1, 1, 2);
        GradientVolume g = GradientVolume.compute(v, ValueRange.of(v));
        assertEquals(Math.sqrt(0.125), g.gmax(), 1e-12);
        int diagonal = (int) Math.round(FULL * Math.sqrt(0.5));
        assertTexel(g, 1, 1, 0, diagonal, diagonal, ZERO, FULL);
    }

    @Test
    void theGhostLayerZeroesTheComponentsAcrossItsFacesAndKeepsTheOthers() {
        // v = (i + j)/2 on a 2x2x1 grid: g = (0.25, 0.25, 0) at every voxel
        Volume v = TestVolumes.of(2, 2, 1, 0, 1, 1, 2);
        GradientVolume g = GradientVolume.compute(v, ValueRange.of(v));
        assertEquals(4 * 4 * 3, g.gridX() * g.gridY() * g.gridZ());
        int diagonal = (int) Math.round(FULL * Math.sqrt(0.5));
        assertTexel(g, -1, 0, 0, ZERO, diagonal, ZERO, diagonal); // beyond x = 0: x across, y along
        assertTexel(g, 2, 1, 0, ZERO, diagonal, ZERO, diagonal);
        assertTexel(g, 1, 2, 0, diagonal, ZERO, ZERO, diagonal); // beyond y = 1
        assertTexel(g, 0, 0, -1, diagonal, diagonal, ZERO, FULL); // beyond z: z was 0 already
        assertTexel(g, -1, -1, 1, ZERO, ZERO, ZERO, ZERO); // a corner: across x and y
    }

    @Test
    void negativeDifferencesKeepTheirSign() {
        Volume falling = TestVolumes.of(3, 1, 1, 2, 1, 0);
        GradientVolume g = GradientVolume.compute(falling, ValueRange.of(falling));
        assertTexel(g, 1, 0, 0, -FULL, ZERO, ZERO, FULL);
    }

    @Test
    void zeroGradientsAreStoredExactly() {
        Volume flat = TestVolumes.of(2, 2, 2, 7, 7, 7, 7, 7, 7, 7, 7);
        GradientVolume g = GradientVolume.compute(flat, ValueRange.of(flat));
        assertEquals(0, g.gmax());
        for (int n = 0; n < 8; n++) assertTexel(g, n % 2, n / 2 % 2, n / 4, ZERO, ZERO, ZERO, ZERO);
    }

    @Test
    void zeroRegionInsideAVaryingVolume() {
        // raw -100 (normalized 0) for i < 3, else k (normalized k/4): flat for i = 0, 1; rising along z for i = 4, 5
        float[] values = new float[6 * 3 * 5];
        for (int n = 0; n < values.length; n++) values[n] = n % 6 < 3 ? -100 : n / 18;
        Volume v = TestVolumes.of(6, 3, 5, values);
        GradientVolume g = GradientVolume.compute(v, new ValueRange(0, 4));
        for (int n = 0; n < 3 * 5; n++) {
            assertTexel(g, 0, n % 3, n / 3, ZERO, ZERO, ZERO, ZERO);
            assertTexel(g, 1, n % 3, n / 3, ZERO, ZERO, ZERO, ZERO);
        }
        // largest at the step's upper side on the top slice: g = ((1 - 0)/2, 0, (1 - 0.75)/2)
        double gmax = Math.hypot(0.5, 0.125);
        assertEquals(gmax, g.gmax(), 1e-12);
        int quarter = (int) Math.round(FULL * 0.25 / gmax), eighth = (int) Math.round(FULL * 0.125 / gmax);
        assertTexel(g, 5, 1, 2, ZERO, ZERO, quarter, quarter);
        assertTexel(g, 5, 1, 0, ZERO, ZERO, eighth, eighth);
    }

    @Test
    void matchesTheContractOnEveryVoxelOfARescaledSignedVolume() {
        // more slices than parallel runs, so that runs meet in the middle of the volume
        Volume v = TestVolumes.random(13, 9, 41, VoxelType.INT16, -0.5, 100);
        ValueRange range = new ValueRange(v.min() * 0.8, v.max() * 0.7);
        GradientVolume g = GradientVolume.compute(v, range);
        double gmax = 0;
        double[][] gradients = new double[(int) v.voxelCount()][];
        for (int k = 0; k < v.nz(); k++) {
            for (int j = 0; j < v.ny(); j++) {
                for (int i = 0; i < v.nx(); i++) {
                    double[] d = {
                        (normalized(v, range, i + 1, j, k) - normalized(v, range, i - 1, j, k)) / 2,
                        (normalized(v, range, i, j + 1, k) - normalized(v, range, i, j - 1, k)) / 2,
                        (normalized(v, range, i, j, k + 1) - normalized(v, range, i, j, k - 1)) / 2
                    };
                    gradients[(int) v.index(i, j, k)] = d;
                    gmax = Math.max(gmax, Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
                }
            }
        }
        assertEquals(gmax, g.gmax(), 1e-6);
        for (int k = 0; k < v.nz(); k++) {
            for (int j = 0; j < v.ny(); j++) {
                for (int i = 0; i < v.nx(); i++) {
                    double[] d = gradients[(int) v.index(i, j, k)];
                    double length = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                    for (int c = 0; c < 3; c++) {
                        assertEquals(
                                FULL * d[c] / gmax,
                                g.texel(i, j, k, c),
                                1.0,
                                "gradient " + c + " at " + i + "," + j + "," + k);
                    }
                    assertEquals(
                            FULL * length / gmax,
                            g.texel(i, j, k, MAGNITUDE),
                            1.0,
                            "magnitude at " + i + "," + j + "," + k);
                }
            }
        }
    }

    @Test
    void reportsProgressAndStopsWhenCancelled() {
        Volume v = TestVolumes.random(8, 8, 30, VoxelType.UINT8, 1, 0);
        AtomicInteger reports = new AtomicInteger();
        GradientVolume.compute(
                v, ValueRange.of(v), new TaskProgress((stage, fraction) -> reports.incrementAndGet(), () -> false));
        assertTrue(reports.get() >= 2 * v.nz(), "a report per slice and pass, got " + reports.get());
        AtomicInteger polls = new AtomicInteger();
        TaskProgress cancelled = new TaskProgress(ProgressListener.NONE, () -> polls.incrementAndGet() > 5);
        assertThrows(CancellationException.class, () -> GradientVolume.compute(v, ValueRange.of(v), cancelled));
    }

    /** The normalized value of voxel (i, j, k), indices clamped to the grid. */
    private static double normalized(Volume v, ValueRange range, int i, int j, int k) {
        return range.normalize(v.value(clamp(i, v.nx()), clamp(j, v.ny()), clamp(k, v.nz())));
    }

    private static int clamp(int i, int n) {
        return Math.max(0, Math.min(n - 1, i));
    }

    private static void assertTexel(GradientVolume g, int i, int j, int k, int x, int y, int z, int magnitude) {
        String at = " at " + i + "," + j + "," + k;
        assertEquals(x, g.texel(i, j, k, X), "x" + at);
        assertEquals(y, g.texel(i, j, k, Y), "y" + at);
        assertEquals(z, g.texel(i, j, k, Z), "z" + at);
        assertEquals(magnitude, g.texel(i, j, k, MAGNITUDE), "magnitude" + at);
    }
}
