package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Vec3;

/**
 * The patient directions at a view's edges, a slice's plane and edges, and the orientation cube, from the camera
 * of docs/rendering.md section 4 and the display frame of section 7. Labels are compared exactly (they come from
 * comparisons of the camera's vectors, far from any threshold here); projected areas to 1e-12 (double rounding of
 * a few products).
 */
class OrientationLabelsTest {
    private static Camera at(double azimuth, double elevation) {
        return Camera.defaults().withOrbit(azimuth, elevation, 3);
    }

    @Test
    void theAnteriorViewHasThePatientsLeftOnTheRightAndTheHeadUp() {
        assertEquals(new OrientationLabels("R", "L", "S", "I"), OrientationLabels.ofView(at(0, 0)));
    }

    @Test
    void posteriorLateralAndObliqueViews() {
        assertEquals(new OrientationLabels("L", "R", "S", "I"), OrientationLabels.ofView(at(180, 0)), "posterior");
        assertEquals(new OrientationLabels("A", "P", "S", "I"), OrientationLabels.ofView(at(90, 0)), "from the left");
        assertEquals(new OrientationLabels("P", "A", "S", "I"), OrientationLabels.ofView(at(-90, 0)), "from the right");
        assertEquals(
                new OrientationLabels("RA", "LP", "S", "I"),
                OrientationLabels.ofView(at(45, 0)),
                "halfway: two letters");
        assertEquals(new OrientationLabels("R", "L", "S", "I"), OrientationLabels.ofView(at(20, 0)), "20°: dominant");
        assertEquals(
                new OrientationLabels("R", "L", "SP", "IA"),
                OrientationLabels.ofView(at(0, 45)),
                "from above the front, up tilts backwards");
    }

    @Test
    void topAndBottomViews() {
        // from above (the limit up of section 4 at b = 90: −(sin a, 0, cos a), towards the back of the head)
        assertEquals(new OrientationLabels("R", "L", "P", "A"), OrientationLabels.ofView(at(0, 90)));
        assertEquals(new OrientationLabels("R", "L", "A", "P"), OrientationLabels.ofView(at(0, -90)), "from below");
    }

    @Test
    void slicesOfARasVolumeAreNamedAndLabelled() {
        Mat4 ras = Mat4.ofRows(2, 0, 0, -90, 0, 2, 0, -126, 0, 0, 2, -72, 0, 0, 0, 1); // avg152T1's
        assertEquals(Optional.of(SlicePlane.AXIAL), SlicePlane.of(ras, SliceAxis.Z));
        assertEquals(Optional.of(SlicePlane.CORONAL), SlicePlane.of(ras, SliceAxis.Y));
        assertEquals(Optional.of(SlicePlane.SAGITTAL), SlicePlane.of(ras, SliceAxis.X));
        // columns run along i (towards R), rows down along j (towards A): the top of an axial slice is posterior
        assertEquals(new OrientationLabels("L", "R", "P", "A"), OrientationLabels.ofSlice(ras, SliceAxis.Z));
        assertEquals(new OrientationLabels("L", "R", "I", "S"), OrientationLabels.ofSlice(ras, SliceAxis.Y));
        assertEquals(new OrientationLabels("P", "A", "I", "S"), OrientationLabels.ofSlice(ras, SliceAxis.X));
    }

    @Test
    void aDicomSeriesInLpsHasItsUsualAxialLayout() {
        Mat4 lps = Mat4.ofRows(-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 2, 1500, 0, 0, 0, 1); // the VHF head's
        assertEquals(new OrientationLabels("R", "L", "A", "P"), OrientationLabels.ofSlice(lps, SliceAxis.Z));
        assertEquals("axial", SlicePlane.of(lps, SliceAxis.Z).orElseThrow().label());
    }

    @Test
    void obliqueSlicesAreNotNamed() {
        double c = Math.cos(Math.toRadians(40)), s = Math.sin(Math.toRadians(40));
        // slices tilted 40° about the left-right axis: neither axial nor coronal
        Mat4 tilted = Mat4.ofRows(1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1);
        assertEquals(Optional.empty(), SlicePlane.of(tilted, SliceAxis.Z));
        assertEquals(Optional.of(SlicePlane.SAGITTAL), SlicePlane.of(tilted, SliceAxis.X), "still sagittal");
        double c2 = Math.cos(Math.toRadians(25)), s2 = Math.sin(Math.toRadians(25));
        Mat4 gantry = Mat4.ofRows(1, 0, 0, 0, 0, c2, -s2, 0, 0, s2, c2, 0, 0, 0, 0, 1);
        assertEquals(Optional.of(SlicePlane.AXIAL), SlicePlane.of(gantry, SliceAxis.Z), "a 25° gantry tilt: axial");
    }

    @Test
    void theCubeFromTheFrontShowsItsAnteriorFaceSquare() {
        List<OrientationCube.Face> faces = OrientationCube.visibleFaces(at(0, 0));
        assertEquals(1, faces.size());
        OrientationCube.Face a = faces.get(0);
        assertEquals("A", a.label());
        assertEquals(1, a.facing(), 1e-12);
        for (Vec3 corner : a.corners()) {
            assertEquals(1, Math.abs(corner.x()), 1e-12);
            assertEquals(1, Math.abs(corner.y()), 1e-12);
            assertEquals(1, corner.z(), 1e-12, "the face lies one half-edge towards the eye");
        }
    }

    @Test
    void theCubeTurnsWithTheCamera() {
        List<OrientationCube.Face> faces = OrientationCube.visibleFaces(at(30, 20));
        assertEquals(
                List.of("L", "S", "A"),
                faces.stream().map(OrientationCube.Face::label).toList());
        Camera c = at(30, 20);
        for (OrientationCube.Face f : faces) {
            // an orthographic projection scales a face's area 4 by its facing cosine, counterclockwise on screen
            assertEquals(4 * f.facing(), signedArea(f.corners()), 1e-12, f.label());
            Vec3 centre = f.centre();
            assertEquals(f.normal().dot(c.right()), centre.x(), 1e-12, f.label() + " centre");
            assertEquals(f.normal().dot(c.up()), centre.y(), 1e-12, f.label() + " centre");
        }
        assertTrue(faces.get(0).centre().x() > 0, "the left face shows on the right, as the view's labels say");
        List<OrientationCube.Face> corner =
                OrientationCube.visibleFaces(at(-135, -Math.toDegrees(Math.atan(1 / Math.sqrt(2)))));
        assertEquals(
                List.of("R", "I", "P"),
                corner.stream().map(OrientationCube.Face::label).toList());
        for (OrientationCube.Face f : corner)
            assertEquals(1 / Math.sqrt(3), f.facing(), 1e-12, "seen along a diagonal");
        assertEquals(
                List.of("P"),
                OrientationCube.visibleFaces(at(180, 0)).stream()
                        .map(OrientationCube.Face::label)
                        .toList());
    }

    /** The shoelace formula over the corners' screen x and y. */
    private static double signedArea(List<Vec3> corners) {
        double twice = 0;
        for (int i = 0; i < corners.size(); i++) {
            Vec3 p = corners.get(i), q = corners.get((i + 1) % corners.size());
            twice += p.x() * q.y() - q.x() * p.y();
        }
        return twice / 2;
    }
}
