package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.ByteBuffer;
import org.junit.jupiter.api.Test;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * Trilinear reconstruction reproduces a linear function exactly, so on a volume whose stored voxel (i, j, k) is
 * {@code i + 8j + 64k} (dims 3×4×5, each axis its own weight and size, rescaled by slope 2 and intercept −10) every
 * point inside the voxel centres' hull has a value known in closed form, every gradient is the constant one, and
 * outside the hull the edge voxels continue. Tolerance 1e-12: double rounding of values up to 300.
 */
class TrilinearFieldTest {
    private static final int NX = 3, NY = 4, NZ = 5;
    private static final Volume LINEAR = linear();
    /** Physical range: 2·0 − 10 to 2·(2 + 24 + 256) − 10. */
    private static final ValueRange RANGE = new ValueRange(-10, 2 * (2 + 8 * 3 + 64 * 4) - 10);

    private static final double EPS = 1e-12;

    private static Volume linear() {
        Volume.Builder b = Volume.builder(NX, NY, NZ, VoxelType.UINT16).rescale(2, -10);
        ByteBuffer d = b.allocate();
        for (int k = 0; k < NZ; k++)
            for (int j = 0; j < NY; j++)
                for (int i = 0; i < NX; i++) d.putShort(2 * (i + NX * (j + NY * k)), (short) (i + 8 * j + 64 * k));
        return b.build();
    }

    /** The normalized value at continuous voxel coordinates (u, s, t), centres at integers, clamped to the grid. */
    private static double expected(double u, double s, double t) {
        u = Math.max(0, Math.min(NX - 1, u));
        s = Math.max(0, Math.min(NY - 1, s));
        t = Math.max(0, Math.min(NZ - 1, t));
        return RANGE.normalize(2 * (u + 8 * s + 64 * t) - 10);
    }

    @Test
    void valuesBetweenCentresAreExactAndClampedOutside() {
        VolumeField f = new VolumeField(LINEAR, RANGE);
        assertEquals(NX, f.nx());
        assertEquals(NY, f.ny());
        assertEquals(NZ, f.nz());
        double[][] points = {
            {0.5, 0.5, 0.5},
            {0.3, 0.71, 0.44},
            {0.2, 0.2, 0.9},
            {0.8, 0.15, 0.25},
            {0.61, 0.87, 0.12},
            {0, 0, 0},
            {1, 1, 1},
            {-0.2, 0.5, 0.5},
            {0.5, 1.3, 0.5},
            {0.5, 0.5, -1},
            {0.95, 0.05, 0.95}
        };
        for (double[] p : points) {
            double u = p[0] * NX - 0.5, s = p[1] * NY - 0.5, t = p[2] * NZ - 0.5;
            assertEquals(expected(u, s, t), f.value(p[0], p[1], p[2]), EPS, "at " + java.util.Arrays.toString(p));
        }
    }

    @Test
    void gradientIsConstantInsideAndHalvedAtTheClampedEdge() {
        VolumeField f = new VolumeField(LINEAR, RANGE);
        double w = 2 * (2 + 8 * 3 + 64 * 4);
        // one voxel either side, halved: the stored weights times the slope, normalized
        double gx = 2 * 1 / w, gy = 2 * 8 / w, gz = 2 * 64 / w;
        double[] g = f.gradient(0.5, 0.5, 0.5);
        assertEquals(gx, g[0], EPS);
        assertEquals(gy, g[1], EPS);
        assertEquals(gz, g[2], EPS);
        assertEquals(Math.sqrt(gx * gx + gy * gy + gz * gz), f.gradientMagnitude(0.5, 0.5, 0.5), EPS);
        // at the centre of the first voxel along x the backward neighbour is clamped: half the difference
        double[] edge = f.gradient(0.5 / NX, 0.5, 0.5);
        assertEquals(gx / 2, edge[0], EPS);
        assertEquals(gy, edge[1], EPS);
    }

    @Test
    void maxGradientIsTheBruteForceMaximumOverVoxelCentres() {
        VolumeField f = new VolumeField(LINEAR, RANGE);
        double max = 0;
        for (int k = 0; k < NZ; k++)
            for (int j = 0; j < NY; j++)
                for (int i = 0; i < NX; i++)
                    max = Math.max(max, f.gradientMagnitude((i + 0.5) / NX, (j + 0.5) / NY, (k + 0.5) / NZ));
        assertEquals(max, f.maxGradientMagnitude(), EPS);
        double w = 2 * (2 + 8 * 3 + 64 * 4);
        assertEquals(Math.sqrt(1 + 64 + 4096) * 2 / w, max, EPS, "reached in the interior");
    }
}
