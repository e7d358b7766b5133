package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.math.Mat4;
import tiger.math.Ray;
import tiger.math.Vec3;
import tiger.volume.OrientedAnatomy;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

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

    @Test
    void anUprightAffineGivesTheContractBoxWithTheDisplayFramesAxes() {
        // RAS with spacing 1 × 1 × 2: i runs to the patient's right (display −x), j anterior (+z), k superior (+y)
        VolumeBox box = VolumeBox.oriented(256, 256, 113, Mat4.ofRows(1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 2, 7, 0, 0, 0, 1));
        VolumeBox plain = VolumeBox.of(256, 256, 113, 1, 1, 2);
        assertTrue(box.oriented());
        assertFalse(plain.oriented());
        assertEquals(plain.halfSize(), box.halfSize());
        assertEquals(plain.referenceStep(), box.referenceStep());
        assertAxis(-1, 0, 0, box.pointToWorld(new Vec3(1, 0, 0)));
        assertAxis(0, 0, 1, box.pointToWorld(new Vec3(0, 1, 0)));
        assertAxis(0, 1, 0, box.pointToWorld(new Vec3(0, 0, 1)));
    }

    /** Compares by value, so that −0 equals 0. */
    private static void assertAxis(double x, double y, double z, Vec3 actual) {
        assertEquals(0, new Vec3(x, y, z).minus(actual).length(), actual.toString());
    }

    @Test
    void anObliqueBoxIsTheAffinesParallelepipedCentredAndScaled() {
        for (Mat4 m : new Mat4[] {OrientedAnatomy.oblique(), OrientedAnatomy.sheared()}) {
            int[] n = {14, 11, 9};
            VolumeBox box = VolumeBox.oriented(n[0], n[1], n[2], m);
            double extent = 0, shortest = Double.POSITIVE_INFINITY;
            for (int a = 0; a < 3; a++) {
                double length = new Vec3(m.get(0, a), m.get(1, a), m.get(2, a)).length();
                extent = Math.max(extent, n[a] * length);
                shortest = Math.min(shortest, length);
            }
            assertEquals(shortest / extent, box.referenceStep(), 1e-15, "delta = min |m_i| scale");
            Vec3 h = box.halfSize();
            Vec3 centre = m.transformPoint(new Vec3((n[0] - 1) / 2.0, (n[1] - 1) / 2.0, (n[2] - 1) / 2.0));
            for (int corner = 0; corner < 8; corner++) {
                Vec3 b = new Vec3(
                        (corner & 1) == 0 ? -h.x() : h.x(),
                        (corner & 2) == 0 ? -h.y() : h.y(),
                        (corner & 4) == 0 ? -h.z() : h.z());
                // the corner's index: -1/2 or n - 1/2 along each axis
                Vec3 index = new Vec3(
                        (corner & 1) == 0 ? -0.5 : n[0] - 0.5,
                        (corner & 2) == 0 ? -0.5 : n[1] - 0.5,
                        (corner & 4) == 0 ? -0.5 : n[2] - 0.5);
                Vec3 ras = m.transformPoint(index).minus(centre).times(1 / extent);
                Vec3 expected = new Vec3(-ras.x(), ras.z(), ras.y());
                assertEquals(0, box.pointToWorld(b).minus(expected).length(), 1e-14, "corner " + corner + " of " + m);
                assertEquals(0, box.vectorToBox(expected).minus(b).length(), 1e-14);
            }
        }
    }

    @Test
    void theShadingNormalIsTheGradientTakenThroughTheInverseTranspose() {
        // N = J^(-T) g: its component along voxel axis i, one voxel long in the world (J e_i), is g_i
        VolumeBox box = VolumeBox.oriented(14, 11, 9, OrientedAnatomy.sheared());
        double[] g = {0.3, -0.7, 0.2};
        Vec3 n = box.normal(g);
        Vec3 w = box.voxelSize();
        for (int a = 0; a < 3; a++) {
            Vec3 step = box.pointToWorld(new Vec3(a == 0 ? w.x() : 0, a == 1 ? w.y() : 0, a == 2 ? w.z() : 0));
            assertEquals(g[a], n.dot(step), 1e-12, "axis " + a);
        }
    }

    @Test
    void worldClipPlanesAndRaysKeepTheirMeaningInTheBoxFrame() {
        VolumeBox box = VolumeBox.oriented(14, 11, 9, OrientedAnatomy.oblique());
        ClipPlane world = new ClipPlane(new Vec3(0.4, -1, 0.3), 0.05);
        ClipPlane local = box.toBoxFrame(world);
        Ray ray = ray(0.2, -0.1, 3, -0.1, 0.05, -1);
        VolumeBox.Segment s = box.clip(ray).orElseThrow();
        for (double f = 0; f <= 1; f += 0.125) {
            Vec3 x = ray.at(s.tIn() + f * s.length());
            assertEquals(world.keeps(x), local.keeps(box.vectorToBox(x)), "at " + x);
            // the segment's points are those of the parallelepiped, its ends on its faces
            Vec3 p = box.toTexture(x);
            for (int a = 0; a < 3; a++) assertTrue(p.get(a) > -1e-12 && p.get(a) < 1 + 1e-12, p.toString());
        }
        Vec3 in = box.toTexture(ray.at(s.tIn())), out = box.toTexture(ray.at(s.tOut()));
        assertTrue(onAFace(in) && onAFace(out), in + " " + out);
        // a plane through the middle of the segment ends it there, at the world's t
        double middle = s.tIn() + s.length() / 2;
        Vec3 d = ray.direction();
        Clipping half = Clipping.NONE.withPlanes(List.of(new ClipPlane(d, d.dot(ray.at(middle)))));
        assertEquals(middle, box.clip(ray, half).orElseThrow().tOut(), 1e-12);
    }

    private static boolean onAFace(Vec3 p) {
        for (int a = 0; a < 3; a++) {
            if (Math.abs(p.get(a)) < 1e-12 || Math.abs(p.get(a) - 1) < 1e-12) return true;
        }
        return false;
    }

    @Test
    void aSingularAffineIsRefused() {
        Mat4 flat = Mat4.ofRows(1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1); // k's column in the i-j plane
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> VolumeBox.oriented(4, 4, 4, flat));
        assertTrue(e.getMessage().contains("singular"), e.getMessage());
        Mat4 zero = Mat4.ofRows(1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
        assertTrue(assertThrows(IllegalArgumentException.class, () -> VolumeBox.oriented(4, 4, 4, zero))
                .getMessage()
                .contains("column 1"));
        // a volume whose file gave such an affine is shown unplaced, as before affines were read
        Volume v = SyntheticVolumes.constant(4, 4, 4, 1).withAffine(zero);
        assertFalse(VolumeBox.of(v).oriented());
        assertEquals(VolumeBox.of(4, 4, 4, 1, 1, 1).halfSize(), VolumeBox.of(v).halfSize());
    }
}
