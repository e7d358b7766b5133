package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.tf.TransferFunction1DTest.assertRgba;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Rgba;

class TransferFunction2DTest {
    private static final Rgba CLEAR = new Rgba(0, 0, 0, 0);
    private static final Rgba ORANGE = new Rgba(1, 0.5, 0, 0.8);
    private static final Rgba CYAN = new Rgba(0, 0.8, 1, 0.4);

    /** A hard rectangle over low gradients and a soft triangle on the boundary at 0.7. */
    private final RectangleWidget box = new RectangleWidget(0.1, 0.0, 0.4, 0.5, ORANGE, 0);

    private final TriangleWidget boundary = new TriangleWidget(0.7, 0.4, 1, CYAN, 1);
    private final TransferFunction2D tf = TransferFunction2D.of(box, boundary);

    @Test
    void aHardRectangleIsItsColourInsideAndClearOutside() {
        assertEquals(ORANGE, tf.evaluate(0.25, 0.25));
        assertEquals(ORANGE, tf.evaluate(0.1, 0.5));
        assertEquals(CLEAR, tf.evaluate(0.45, 0.25));
        assertEquals(CLEAR, tf.evaluate(0.25, 0.55));
    }

    @Test
    void aSoftEdgeFadesLinearlyOverItsShareOfTheHalfSize() {
        RectangleWidget soft = new RectangleWidget(0, 0, 1, 1, ORANGE, 0.5);
        assertEquals(0.8, soft.opacityAt(0.5, 0.5), 1e-12);
        assertEquals(0.8, soft.opacityAt(0.25, 0.5), 1e-12);
        assertEquals(0.4, soft.opacityAt(0.125, 0.5), 1e-12);
        assertEquals(0.2, soft.opacityAt(0.5, 0.0625), 1e-12);
    }

    @Test
    void aTriangleWidensWithGradientFromItsApexAtTheBottom() {
        assertEquals(0.4, boundary.opacityAt(0.7, 0.5), 1e-12);
        assertEquals(0.2, boundary.opacityAt(0.75, 0.5), 1e-12);
        assertEquals(0, boundary.opacityAt(0.81, 0.5));
        assertEquals(0.2, boundary.opacityAt(0.8, 1), 1e-12);
        assertTrue(boundary.opacityAt(0.72, 0.1) < boundary.opacityAt(0.72, 0.9));
    }

    @Test
    void overlapsTakeTheLargestOpacityAndTheOpacityWeightedColour() {
        RectangleWidget under = new RectangleWidget(0, 0, 1, 1, CYAN, 0);
        Rgba both = TransferFunction2D.of(box, under).evaluate(0.25, 0.25);
        double wo = ORANGE.a(), wc = CYAN.a();
        assertRgba(
                new Rgba(
                        (wo * 1 + wc * 0) / (wo + wc),
                        (wo * 0.5 + wc * 0.8) / (wo + wc),
                        (wo * 0 + wc * 1) / (wo + wc),
                        0.8),
                both);
    }

    @Test
    void theBakedTableMatchesTheWidgetsAtTexelCentresWithGradientUpTheImage(@TempDir Path dir) throws IOException {
        int n = 40;
        TransferFunctionImage baked = tf.bake(n);
        assertEquals(n, baked.width());
        assertEquals(n, baked.height());
        for (int row = 0; row < n; row++) {
            for (int x = 0; x < n; x++) {
                assertRgba(tf.evaluate((x + 0.5) / n, (row + 0.5) / n), baked.texel(x, row), 1e-6);
            }
        }
        // Through the PNG: the rectangle (gradient < 0.5) lies in the lower half of the picture.
        Path png = dir.resolve("tf.png");
        TransferFunctionPngWriter.write(baked, PngDepth.BITS_16, png);
        TransferFunctionImage read = TransferFunctionImage.read(png);
        assertRgba(ORANGE, read.lookup2D(0.25, 0.1), 1e-4);
        assertRgba(CLEAR, read.lookup2D(0.25, 0.9), 1e-4);
        double v = 27.5 / n, y = 30.5 / n;
        assertTrue(tf.evaluate(v, y).a() > 0.2);
        assertRgba(tf.evaluate(v, y), read.lookup2D(v, y), 1e-4);
        assertRgba(CLEAR, read.lookup2D(0.95, y), 1e-4);
    }

    @Test
    void reshapingByHandlesKeepsTheOppositeCornerAndTheApex() {
        RectangleWidget dragged = box.withHandle(2, 0.05, 0.7);
        assertEquals(new RectangleWidget(0.05, 0.0, 0.1, 0.7, ORANGE, 0), dragged);
        TriangleWidget widened = boundary.withHandle(1, 0.9, 0.8);
        assertEquals(0.7, widened.apex());
        assertEquals(0.4, widened.width(), 1e-12);
        assertEquals(0.8, widened.height());
    }
}
