package tiger.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import tiger.math.Vec3;

/** The letters of a patient direction; exact, they are decided by comparisons. */
class PatientDirectionTest {
    @Test
    void theAxesAreTheirLetters() {
        assertEquals("R", PatientDirection.of(new Vec3(1, 0, 0)));
        assertEquals("L", PatientDirection.of(new Vec3(-2, 0, 0)));
        assertEquals("A", PatientDirection.of(new Vec3(0, 0.5, 0)));
        assertEquals("P", PatientDirection.of(new Vec3(0, -1, 0)));
        assertEquals("S", PatientDirection.of(new Vec3(0, 0, 1)));
        assertEquals("I", PatientDirection.of(new Vec3(0, 0, -1)));
    }

    @Test
    void nearTheDiagonalTwoLettersTheLargerFirst() {
        assertEquals("LA", PatientDirection.of(new Vec3(-1, 1, 0)), "at 45°, in the axes' order");
        assertEquals("AL", PatientDirection.of(new Vec3(-0.9, 1, 0)));
        assertEquals("SP", PatientDirection.of(new Vec3(0, -0.6, 1)), "31° from S: both");
        assertEquals("S", PatientDirection.of(new Vec3(0, -0.55, 1)), "29° from S: the dominant one");
        assertEquals("R", PatientDirection.of(new Vec3(1, 0.3, 0.3)), "the third axis never counts");
    }

    @Test
    void theDisplayFrameIsLeftSuperiorAnterior() {
        // x_D = −x_RAS, y_D = z_RAS, z_D = y_RAS
        assertEquals(new Vec3(-2, 5, 3), PatientDirection.rasOfDisplay(new Vec3(2, 3, 5)));
        // the patient's right (+x_RAS) is the display's −x, anterior (+y) its +z, superior (+z) its +y
        assertEquals(new Vec3(-2, 5, 3), PatientDirection.displayOfRas(new Vec3(2, 3, 5)));
        Vec3 v = new Vec3(0.3, -1.7, 2.9);
        assertEquals(v, PatientDirection.displayOfRas(PatientDirection.rasOfDisplay(v)));
    }

    @Test
    void noDirectionIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> PatientDirection.of(Vec3.ZERO));
        assertThrows(IllegalArgumentException.class, () -> PatientDirection.of(new Vec3(Double.NaN, 0, 0)));
    }
}
