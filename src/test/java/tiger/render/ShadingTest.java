package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import tiger.math.Vec3;

/** The shading formula of {@link Shading}'s contract, on values worked out by hand (tolerance 1e-12: rounding). */
class ShadingTest {
    private static final double EPS = 1e-12;

    @Test
    void shadeIsAmbientPlusDiffusePlusSpecularClamped() {
        Shading s = new Shading(0.25, 0.5, 0.125, 2);
        // 0.5·(0.25 + 0.5·0.5) + 0.125·0.5² = 0.25 + 0.03125
        assertEquals(0.28125, s.shade(0.5, 0.5), EPS);
        assertEquals(0.125, s.shade(0, 1), EPS, "a black sample still gets the highlight");
        assertEquals(0.125, s.shade(0.5, 0), EPS, "facing away: ambient only");
        assertEquals(1, new Shading(1, 1, 1, 1).shade(1, 1), "clamped to 1");
        assertEquals(0.875, new Shading(1, 0, 0, 1).shade(0.875, 0.3), EPS, "pure ambient 1 keeps the colour");
        assertEquals(0, new Shading(0, 0, 0, 1).shade(0.5, 0.5), "all zero: black");
        assertEquals(0, s.shade(-1, 0), "clamped to 0");
    }

    @Test
    void facingIsTheCosineBetweenTheWorldNormalAndTheEye() {
        VolumeBox cube = VolumeBox.of(1, 1, 1, 1, 1, 1); // one voxel: world size 1
        assertEquals(1, facing(cube, 0, 0, 2, new Vec3(0, 0, 1)), EPS);
        assertEquals(1, facing(cube, 0, 0, -2, new Vec3(0, 0, 1)), EPS, "two-sided");
        assertEquals(0, facing(cube, 3, 0, 0, new Vec3(0, 0, 1)), EPS, "edge-on");
        double h = Math.sqrt(0.5);
        assertEquals(h, facing(cube, 1, 0, 1, new Vec3(0, 0, 1)), EPS, "45 degrees");
        assertEquals(h, facing(cube, 0, 1, 1, new Vec3(0, 1, 0)), EPS);
        assertEquals(0.6, facing(cube, 3, 4, 0, new Vec3(1, 0, 0)), EPS, "normalized by the length");
        assertEquals(0.8, facing(cube, 3, 4, 0, new Vec3(0, 1, 0)), EPS);
        // a voxel twice as long in x halves the x gradient in world units: g = (2, 0, 1) becomes (1, 0, 1)
        assertEquals(h, facing(VolumeBox.of(1, 1, 1, 2, 1, 1), 2, 0, 1, new Vec3(1, 0, 0)), EPS);
        assertEquals(h, facing(VolumeBox.of(1, 1, 1, 1, 2, 1), 0, 2, 1, new Vec3(0, 1, 0)), EPS);
        assertEquals(h, facing(VolumeBox.of(1, 1, 1, 1, 1, 2), 1, 0, 2, new Vec3(0, 0, 1)), EPS);
        assertEquals(-1, facing(cube, 0, 0, 0, new Vec3(0, 0, 1)), "no gradient: no normal");
    }

    private static double facing(VolumeBox box, double gx, double gy, double gz, Vec3 towardsEye) {
        return Shading.facing(box.normal(new double[] {gx, gy, gz}), towardsEye);
    }

    @Test
    void coefficientsMustBeFiniteAndNonNegative() {
        assertThrows(IllegalArgumentException.class, () -> new Shading(-0.1, 0, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new Shading(0, -0.1, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new Shading(0, 0, -0.1, 1));
        assertThrows(IllegalArgumentException.class, () -> new Shading(0, 0, 0, 0.99));
        assertThrows(IllegalArgumentException.class, () -> new Shading(Double.POSITIVE_INFINITY, 0, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new Shading(Double.NaN, 0, 0, 1));
        assertEquals(1, new Shading(0, 0, 0, 1).shininess(), "the bounds themselves are allowed");
    }
}
