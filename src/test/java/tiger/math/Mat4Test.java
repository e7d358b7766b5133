package tiger.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class Mat4Test {
    @Test
    void inverseUndoesTheMatrix() {
        Mat4 view = Mat4.lookAt(new Vec3(1, 2, 3), new Vec3(0.1, 0, 0), new Vec3(0, 1, 0));
        Mat4 m = Mat4.perspective(35, 1.3, 0.2, 9).times(view);
        Mat4 product = m.inverse().times(m);
        for (int row = 0; row < 4; row++) {
            for (int col = 0; col < 4; col++) assertEquals(Mat4.identity().get(row, col), product.get(row, col), 1e-12);
        }
    }

    @Test
    void perspectiveMapsTheFrustumToTheNdcCube() {
        Mat4 p = Mat4.perspective(60, 2, 1, 10);
        double top = Math.tan(Math.toRadians(30));
        Vec3 nearCorner = p.transformPoint(new Vec3(2 * top, top, -1));
        assertEquals(1, nearCorner.x(), 1e-12);
        assertEquals(1, nearCorner.y(), 1e-12);
        assertEquals(-1, nearCorner.z(), 1e-12);
        assertEquals(1, p.transformPoint(new Vec3(0, 0, -10)).z(), 1e-12);
    }

    @Test
    void orthographicMapsTheBoxToTheNdcCube() {
        Mat4 o = Mat4.orthographic(3, 1.2, 0.5, 4);
        Vec3 corner = o.transformPoint(new Vec3(-1.5, 0.6, -4));
        assertEquals(-1, corner.x(), 1e-12);
        assertEquals(1, corner.y(), 1e-12);
        assertEquals(1, corner.z(), 1e-12);
        assertEquals(-1, o.transformPoint(new Vec3(0, 0, -0.5)).z(), 1e-12);
    }

    @Test
    void lookAtNeedsADirection() {
        assertThrows(ArithmeticException.class, () -> Mat4.lookAt(Vec3.ZERO, Vec3.ZERO, new Vec3(0, 1, 0)));
        assertThrows(ArithmeticException.class, () -> Mat4.lookAt(Vec3.ZERO, new Vec3(0, 2, 0), new Vec3(0, 1, 0)));
    }
}
