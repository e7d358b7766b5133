package tiger.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class CameraTest {
    private static final double EPS = 1e-12;

    private static void assertVec(Vec3 expected, Vec3 actual, double eps) {
        assertEquals(expected.x(), actual.x(), eps, () -> "x of " + actual);
        assertEquals(expected.y(), actual.y(), eps, () -> "y of " + actual);
        assertEquals(expected.z(), actual.z(), eps, () -> "z of " + actual);
    }

    @Test
    void defaultsAreTheContracts() {
        Camera c = Camera.defaults();
        assertEquals(30, c.azimuth());
        assertEquals(20, c.elevation());
        assertEquals(3, c.distance());
        assertFalse(c.orthographic());
        assertEquals(30, c.fieldOfView());
        assertEquals(1.2, c.viewHeight());
    }

    @Test
    void eyeAtKnownAngles() {
        Camera c = Camera.defaults();
        assertVec(new Vec3(0, 0, 2), c.withOrbit(0, 0, 2).eye(), EPS);
        assertVec(new Vec3(2, 0, 0), c.withOrbit(90, 0, 2).eye(), EPS);
        assertVec(new Vec3(0, 0, -2), c.withOrbit(180, 0, 2).eye(), EPS);
        assertVec(new Vec3(0, 2, 0), c.withOrbit(40, 90, 2).eye(), EPS);
        assertVec(new Vec3(0, -2, 0), c.withOrbit(40, -90, 2).eye(), EPS);
        double s = Math.sqrt(0.5);
        assertVec(new Vec3(0.5 * 3, s * 3, 0.5 * 3), c.withOrbit(45, 45, 3).eye(), EPS);
    }

    @Test
    void upAtThePolesIsTheContractsLimit() {
        for (double a : new double[] {0, 30, 90, 135, 270}) {
            double ra = Math.toRadians(a);
            Vec3 limit = new Vec3(Math.sin(ra), 0, Math.cos(ra));
            assertVec(limit.times(-1), Camera.defaults().withOrbit(a, 90, 3).up(), EPS);
            assertVec(limit, Camera.defaults().withOrbit(a, -90, 3).up(), EPS);
        }
    }

    @Test
    void upIsPlusYMadeOrthogonalToTheView() {
        Vec3 y = new Vec3(0, 1, 0);
        for (double a : new double[] {-170, 0, 30, 95}) {
            for (double b : new double[] {-89.9, -45, 0, 20, 60, 89.9}) {
                Camera c = Camera.defaults().withOrbit(a, b, 3);
                Vec3 f = c.forward();
                Vec3 expected = y.minus(f.times(y.dot(f))).normalized();
                assertVec(expected, c.up(), 1e-9);
                assertEquals(0, c.up().dot(f), EPS);
                assertEquals(1, c.up().length(), EPS);
            }
        }
    }

    @Test
    void basisStraightOnIsTheGlDefault() {
        Camera c = Camera.defaults().withOrbit(0, 0, 3);
        assertVec(new Vec3(0, 0, -1), c.forward(), EPS);
        assertVec(new Vec3(0, 1, 0), c.up(), EPS);
        assertVec(new Vec3(1, 0, 0), c.right(), EPS);
    }

    @Test
    void viewMatrixPutsTheEyeAtTheOriginLookingDownMinusZ() {
        Camera c = Camera.defaults().withOrbit(30, 20, 3);
        assertVec(Vec3.ZERO, c.view().transformPoint(c.eye()), EPS);
        assertVec(new Vec3(0, 0, -3), c.view().transformPoint(Vec3.ZERO), EPS);
        assertVec(new Vec3(0, 1, -3), c.view().transformPoint(c.up()), EPS);
    }

    @Test
    void floatMatricesAreColumnMajorCopies() {
        Camera c = Camera.defaults();
        float[] view = c.view().toFloatArray();
        Mat4 p = c.projection(1.5, 0.1, 10);
        float[] projection = p.toFloatArray();
        for (int row = 0; row < 4; row++) {
            for (int col = 0; col < 4; col++) {
                assertEquals((float) c.view().get(row, col), view[col * 4 + row]);
                assertEquals((float) p.get(row, col), projection[col * 4 + row]);
            }
        }
        assertEquals(-3f, view[14], 1e-6f);
        assertEquals(-1f, projection[11]);
    }

    @Test
    void originProjectsToTheImageCentre() {
        for (Camera c : new Camera[] {
            Camera.defaults(),
            Camera.defaults().withOrthographic(1.2),
            Camera.defaults().withOrbit(-120, 75, 2.5),
            Camera.defaults().withOrbit(10, 90, 4)
        }) {
            for (double aspect : new double[] {0.5, 1, 16.0 / 9}) {
                Vec3 ndc = c.projection(aspect, 0.1, 10).times(c.view()).transformPoint(Vec3.ZERO);
                assertEquals(0, ndc.x(), EPS, c + " aspect " + aspect);
                assertEquals(0, ndc.y(), EPS, c + " aspect " + aspect);
            }
        }
    }

    @Test
    void perspectiveRaysAgreeWithTheInverseProjection() {
        Camera c = Camera.defaults().withOrbit(30, 20, 3).withPerspective(40);
        checkRaysAgainstInverseProjection(c, 7, 5);
    }

    @Test
    void orthographicRaysAgreeWithTheInverseProjection() {
        Camera c = Camera.defaults().withOrbit(-60, -35, 2).withOrthographic(1.5);
        checkRaysAgainstInverseProjection(c, 6, 9);
    }

    private static void checkRaysAgainstInverseProjection(Camera c, int w, int h) {
        Mat4 unproject = c.projection((double) w / h, 0.5, 8).times(c.view()).inverse();
        for (int py = 0; py < h; py++) {
            for (int px = 0; px < w; px++) {
                double ndcX = 2 * (px + 0.5) / w - 1, ndcY = 1 - 2 * (py + 0.5) / h;
                Vec3 near = unproject.transformPoint(new Vec3(ndcX, ndcY, -1));
                Vec3 far = unproject.transformPoint(new Vec3(ndcX, ndcY, 1));
                Ray ray = c.ray(px, py, w, h);
                assertVec(far.minus(near).normalized(), ray.direction(), 1e-9);
                Vec3 offset = near.minus(ray.origin());
                assertEquals(0, offset.cross(ray.direction()).length(), 1e-9, "near point lies on the ray");
                assertEquals(1, ray.direction().length(), EPS);
            }
        }
    }

    @Test
    void orthographicRaysAreParallelAndStartOnThePlaneThroughTheEye() {
        Camera c = Camera.defaults().withOrthographic(1.2);
        for (int[] pixel : new int[][] {{0, 0}, {3, 7}, {9, 9}}) {
            Ray ray = c.ray(pixel[0], pixel[1], 10, 10);
            assertVec(c.forward(), ray.direction(), EPS);
            assertEquals(0, ray.origin().minus(c.eye()).dot(c.forward()), EPS);
        }
        Ray corner = c.ray(0, 0, 10, 10);
        Vec3 offset = corner.origin().minus(c.eye());
        assertEquals(-0.54, offset.dot(c.right()), EPS);
        assertEquals(0.54, offset.dot(c.up()), EPS);
    }

    @Test
    void rowZeroIsTheTopOfTheImage() {
        Camera c = Camera.defaults();
        assertTrue(c.ray(5, 0, 11, 11).direction().dot(c.up()) > 0);
        assertTrue(c.ray(5, 10, 11, 11).direction().dot(c.up()) < 0);
        assertTrue(c.ray(0, 5, 11, 11).direction().dot(c.right()) < 0);
        assertVec(c.forward(), c.ray(5, 5, 11, 11).direction(), EPS);
    }

    @Test
    void rejectsElevationBeyondThePoles() {
        assertThrows(IllegalArgumentException.class, () -> Camera.defaults().withOrbit(0, 90.5, 3));
        assertThrows(IllegalArgumentException.class, () -> Camera.defaults().withOrbit(0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> Camera.defaults().withPerspective(180));
    }
}
