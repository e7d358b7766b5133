package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.math.Ray;
import tiger.math.Vec3;

class VolumeBoxTest {
    private static final VolumeBox CUBE = VolumeBox.of(8, 8, 8, 1, 1, 1);

    private static Ray ray(double ox, double oy, double oz, double dx, double dy, double dz) {
        return new Ray(new Vec3(ox, oy, oz), new Vec3(dx, dy, dz).normalized());
    }

    @Test
    void anisotropicBoxHasItsPhysicalShape() {
        VolumeBox cthead = VolumeBox.of(256, 256, 113, 1, 1, 2);
        assertEquals(new Vec3(0.5, 0.5, 226 / 512.0), cthead.halfSize());
        assertEquals(1 / 256.0, cthead.referenceStep(), 1e-15);
        VolumeBox thin = VolumeBox.of(64, 32, 16, 0.5, 4, 1);
        assertEquals(new Vec3(32 / 256.0, 0.5, 16 / 256.0), thin.halfSize());
        assertEquals(Math.min(2 * 0.125 / 64, Math.min(1.0 / 32, 2 * 0.0625 / 16)), thin.referenceStep(), 1e-15);
    }

    @Test
    void straightRayEntersAndLeavesThroughOppositeFaces() {
        VolumeBox.Segment s = CUBE.clip(ray(0.1, -0.2, 3, 0, 0, -1)).orElseThrow();
        assertEquals(2.5, s.tIn(), 1e-15);
        assertEquals(3.5, s.tOut(), 1e-15);
    }

    @Test
    void eyeInsideStartsAtTheEye() {
        VolumeBox.Segment s = CUBE.clip(ray(0.1, 0, 0.2, 0, 0, -1)).orElseThrow();
        assertEquals(0, s.tIn());
        assertEquals(0.7, s.tOut(), 1e-15);
    }

    @Test
    void rayParallelToAFaceIsClippedByTheOtherSlabsWithoutNaN() {
        VolumeBox.Segment inside = CUBE.clip(ray(0.3, 0.3, 2, 0, 0, -1)).orElseThrow();
        assertEquals(1.5, inside.tIn(), 1e-15);
        VolumeBox.Segment onFace = CUBE.clip(ray(0.5, -0.5, 2, 0, 0, -1)).orElseThrow();
        assertEquals(1.5, onFace.tIn(), 1e-15);
        assertEquals(2.5, onFace.tOut(), 1e-15);
        double g = CUBE.grazingLength();
        assertTrue(CUBE.clip(ray(0.5 + 2 * g, 0, 2, 0, 0, -1)).isEmpty());
        assertEquals(
                1.5,
                CUBE.clip(ray(0.5 + g / 2, 0, 2, 0, 0, -1)).orElseThrow().tIn(),
                1e-15,
                "a float32 rounding of the origin outside the face keeps the ray on it");
    }

    @Test
    void grazingAnEdgeOrACornerMisses() {
        assertTrue(CUBE.clip(ray(0, 1, 0, 1, -1, 0)).isEmpty(), "touches the edge x = y = 0.5");
        assertTrue(CUBE.clip(ray(-0.5, -0.5, 1.5, 1, 1, -1)).isEmpty(), "touches the corner (0.5, 0.5, 0.5)");
    }

    @Test
    void boxBehindTheRayMisses() {
        assertTrue(CUBE.clip(ray(0, 0, 3, 0, 0, 1)).isEmpty());
        assertTrue(CUBE.clip(ray(0, 0, 3, 1, 0, 0)).isEmpty());
    }

    @Test
    void textureCoordinatesSpanTheBox() {
        VolumeBox box = VolumeBox.of(4, 2, 1, 1, 1, 1);
        assertEquals(new Vec3(0, 0, 0), box.toTexture(new Vec3(-0.5, -0.25, -0.125)));
        assertEquals(new Vec3(1, 1, 1), box.toTexture(new Vec3(0.5, 0.25, 0.125)));
        assertEquals(new Vec3(0.5, 0.5, 0.5), box.toTexture(Vec3.ZERO));
    }

    @Test
    void cropBoxIsASmallerBoxInTextureCoordinates() {
        // z from 0.25 to 0.75 of the cube [-0.5, 0.5]^3: world z from -0.25 to 0.25
        Clipping crop = Clipping.NONE.withCrop(new Vec3(0, 0, 0.25), new Vec3(1, 1, 0.75));
        VolumeBox.Segment s = CUBE.clip(ray(0.1, -0.2, 3, 0, 0, -1), crop).orElseThrow();
        assertEquals(2.75, s.tIn(), 1e-15);
        assertEquals(3.25, s.tOut(), 1e-15);
        assertTrue(
                CUBE.clip(ray(0.1, -0.2, 3, 0, 0, -1), crop.withCrop(new Vec3(0.7, 0, 0), new Vec3(1, 1, 1)))
                        .isEmpty(),
                "x = 0.1 lies left of the crop box's x = 0.2");
    }

    @Test
    void clipPlanesBoundTheSegmentFromEitherSide() {
        Ray down = ray(0.1, -0.2, 3, 0, 0, -1);
        // keep z <= 0.1: the ray enters at z = 0.1, t = 2.9
        VolumeBox.Segment near = CUBE.clip(
                        down, Clipping.NONE.withPlanes(List.of(new ClipPlane(new Vec3(0, 0, 2), 0.2))))
                .orElseThrow();
        assertEquals(2.9, near.tIn(), 1e-15);
        assertEquals(3.5, near.tOut(), 1e-15);
        // keep z >= -0.3 (-z <= 0.3): the ray leaves at t = 3.3
        VolumeBox.Segment far = CUBE.clip(
                        down, Clipping.NONE.withPlanes(List.of(new ClipPlane(new Vec3(0, 0, -1), 0.3))))
                .orElseThrow();
        assertEquals(2.5, far.tIn(), 1e-15);
        assertEquals(3.3, far.tOut(), 1e-15);
        // parallel to x <= 0: kept at x = -0.2, dropped at x = 0.1
        Clipping left = Clipping.NONE.withPlanes(List.of(new ClipPlane(new Vec3(1, 0, 0), 0)));
        assertTrue(CUBE.clip(ray(-0.2, 0, 3, 0, 0, -1), left).isPresent());
        assertTrue(CUBE.clip(down, left).isEmpty());
        // two half-spaces that keep nothing together
        Clipping none = Clipping.NONE.withPlanes(
                List.of(new ClipPlane(new Vec3(0, 0, 1), -0.1), new ClipPlane(new Vec3(0, 0, -1), -0.1)));
        assertTrue(CUBE.clip(down, none).isEmpty());
    }
}
