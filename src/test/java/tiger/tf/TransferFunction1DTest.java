package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.math.Rgba;

class TransferFunction1DTest {
    private static final Rgba RED = new Rgba(1, 0, 0, 0.25);
    private static final Rgba GREEN = new Rgba(0, 0.6, 0, 0.75);
    private static final Rgba BLUE = new Rgba(0.1, 0.2, 0.9, 1);

    private final TransferFunction1D tf = TransferFunction1D.of(
            new ControlPoint(0.2, RED), new ControlPoint(0.5, GREEN), new ControlPoint(0.9, BLUE));

    @Test
    void isExactlyEachPointsColourAtItsPosition() {
        for (ControlPoint p : tf.points()) assertEquals(p.colour(), tf.evaluate(p.position()));
    }

    @Test
    void isLinearInEachChannelBetweenNeighbours() {
        assertRgba(mix(RED, GREEN, 0.5), tf.evaluate(0.35));
        assertRgba(mix(RED, GREEN, 0.25), tf.evaluate(0.275));
        assertRgba(mix(GREEN, BLUE, 0.75), tf.evaluate(0.8));
    }

    @Test
    void holdsTheOutermostColoursBeyondThePoints() {
        assertEquals(RED, tf.evaluate(0));
        assertEquals(RED, tf.evaluate(0.1));
        assertEquals(BLUE, tf.evaluate(1));
    }

    @Test
    void pointsSharingAPositionMakeAStepTakingTheLaterOne() {
        TransferFunction1D step = TransferFunction1D.of(
                new ControlPoint(0, RED),
                new ControlPoint(0.5, RED),
                new ControlPoint(0.5, BLUE),
                new ControlPoint(1, BLUE));
        assertEquals(RED, step.evaluate(0.4999));
        assertEquals(BLUE, step.evaluate(0.5));
    }

    @Test
    void listOrderNamesThumbsButPositionsOrderTheCurve() {
        TransferFunction1D shuffled = TransferFunction1D.of(tf.point(2), tf.point(0), tf.point(1));
        assertArrayEquals(new int[] {1, 2, 0}, shuffled.indicesByPosition());
        for (double v = 0; v <= 1; v += 0.01) assertEquals(tf.evaluate(v), shuffled.evaluate(v));
    }

    @Test
    void movingAPointPastAnotherKeepsItsIndex() {
        TransferFunction1D moved = tf.withPoint(0, tf.point(0).withPosition(0.95));
        assertEquals(0.95, moved.point(0).position());
        assertArrayEquals(new int[] {1, 2, 0}, moved.indicesByPosition());
        assertEquals(RED, moved.evaluate(1));
    }

    @Test
    void bakesTheValuesAtTexelCentres() {
        TransferFunction1D atCentres =
                TransferFunction1D.of(new ControlPoint(0.125, RED), new ControlPoint(0.625, BLUE));
        TransferFunctionImage baked = atCentres.bake(4);
        assertEquals(4, baked.width());
        assertEquals(1, baked.height());
        assertRgba(RED, baked.texel(0, 0), 1e-7);
        assertRgba(mix(RED, BLUE, 0.5), baked.texel(1, 0), 1e-7);
        assertRgba(BLUE, baked.texel(2, 0), 1e-7);
        assertRgba(BLUE, baked.texel(3, 0), 1e-7);
    }

    @Test
    void rejectsWhatNoTransferFunctionCanHold() {
        assertThrows(IllegalArgumentException.class, () -> new TransferFunction1D(List.of()));
        assertThrows(IllegalArgumentException.class, () -> new ControlPoint(1.5, RED));
        assertThrows(IllegalArgumentException.class, () -> new ControlPoint(0.5, new Rgba(0, 0, 0, 2)));
        assertThrows(
                IllegalStateException.class,
                () -> TransferFunction1D.of(new ControlPoint(0, RED)).withoutPoint(0));
    }

    static Rgba mix(Rgba a, Rgba b, double t) {
        return new Rgba(
                a.r() + (b.r() - a.r()) * t,
                a.g() + (b.g() - a.g()) * t,
                a.b() + (b.b() - a.b()) * t,
                a.a() + (b.a() - a.a()) * t);
    }

    static void assertRgba(Rgba expected, Rgba actual) {
        assertRgba(expected, actual, 1e-12);
    }

    static void assertRgba(Rgba expected, Rgba actual, double tolerance) {
        assertArrayEquals(
                new double[] {expected.r(), expected.g(), expected.b(), expected.a()},
                new double[] {actual.r(), actual.g(), actual.b(), actual.a()},
                tolerance,
                () -> "expected " + expected + ", got " + actual);
    }
}
