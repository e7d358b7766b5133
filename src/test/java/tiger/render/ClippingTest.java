package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.math.Vec3;

class ClippingTest {
    @Test
    void theDefaultKeepsEverything() {
        assertTrue(Clipping.NONE.cropsNothing());
        assertTrue(Clipping.NONE.planes().isEmpty());
        assertEquals(
                Clipping.NONE,
                RenderSettings.builder(4, 4).mode(CompositingMode.MIP).build().clipping());
    }

    @Test
    void aCropBoxMustLieInTheVolumeAndHaveVolume() {
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class, () -> Clipping.NONE.withCrop(new Vec3(0, 0.6, 0), new Vec3(1, 0.6, 1)));
        assertTrue(e.getMessage().contains("along Y") && e.getMessage().contains("0.6 0.6"), e.getMessage());
        assertThrows(
                IllegalArgumentException.class, () -> Clipping.NONE.withCrop(new Vec3(-0.1, 0, 0), new Vec3(1, 1, 1)));
        assertThrows(
                IllegalArgumentException.class, () -> Clipping.NONE.withCrop(new Vec3(0, 0, 0), new Vec3(1, 1, 1.5)));
        assertThrows(
                IllegalArgumentException.class,
                () -> Clipping.NONE.withCrop(new Vec3(0, 0, Double.NaN), new Vec3(1, 1, 1)));
    }

    @Test
    void aPlaneNeedsANormalAndAtMostSixAreKept() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new ClipPlane(Vec3.ZERO, 0));
        assertTrue(e.getMessage().contains("non-zero normal"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new ClipPlane(new Vec3(1, 0, 0), Double.POSITIVE_INFINITY));
        ClipPlane p = new ClipPlane(new Vec3(0, 1, 0), 0.25);
        assertTrue(p.keeps(new Vec3(0, 0.25, 0)) && !p.keeps(new Vec3(0, 0.26, 0)));
        assertEquals(
                6, Clipping.NONE.withPlanes(Collections.nCopies(6, p)).planes().size());
        e = assertThrows(IllegalArgumentException.class, () -> Clipping.NONE.withPlanes(Collections.nCopies(7, p)));
        assertTrue(e.getMessage().contains("at most 6"), e.getMessage());
        List<ClipPlane> mutable = new java.util.ArrayList<>(List.of(p));
        Clipping c = Clipping.NONE.withPlanes(mutable);
        mutable.clear();
        assertEquals(1, c.planes().size(), "the planes are copied");
    }
}
