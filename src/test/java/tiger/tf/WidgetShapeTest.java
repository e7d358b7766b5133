package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Shape;
import java.awt.geom.Point2D;
import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.math.Rgba;

/**
 * The 2D widgets' shapes as the editor draws and drags them, and their opacity at exact points of their soft edges:
 * every expected value is worked out by hand from the widget's definition (exact binary fractions, so compared with
 * a tolerance of 1e-12).
 */
class WidgetShapeTest {
    private static final Rgba HALF = new Rgba(0.2, 0.4, 0.6, 0.5);
    private static final double EPS = 1e-12;

    @Test
    void triangleOpacityRisesOverItsSoftEdgeAndStopsAtTheTop() {
        // apex 0.5, full width 0.5 at height 0.5: half-width 0.125 at gradient 0.25
        TriangleWidget t = new TriangleWidget(0.5, 0.5, 0.5, HALF, 0.5);
        assertEquals(0.5, t.opacityAt(0.5, 0.25), EPS, "the centre line is fully opaque");
        // softness 0.5 of half-width 0.125 = 0.0625; at 0.03125 inside the edge, half the ramp
        assertEquals(0.25, t.opacityAt(0.5 + 0.125 - 0.03125, 0.25), EPS);
        assertEquals(0.25, t.opacityAt(0.5 - 0.125 + 0.03125, 0.25), EPS, "the edges are symmetric");
        assertEquals(0, t.opacityAt(0.5 + 0.125, 0.25), EPS, "zero on the edge");
        assertEquals(0, t.opacityAt(0.5 + 0.13, 0.25), "zero outside");
        assertEquals(0.5, t.opacityAt(0.5, 0.5), EPS, "the top edge is inside");
        assertEquals(0, t.opacityAt(0.5, 0.5000001), "nothing above the top edge");
        assertEquals(0, t.opacityAt(0.5, -0.0000001), "nothing below gradient 0");
        assertEquals(0, new TriangleWidget(0.5, 0.5, 0, HALF, 0.5).opacityAt(0.5, 0), "a flat triangle is empty");
        assertEquals(
                0.5,
                new TriangleWidget(0.5, 0.5, 0.5, HALF, 0).opacityAt(0.5 + 0.12, 0.25),
                EPS,
                "softness 0 is a hard edge");
    }

    @Test
    void triangleOutlineHandlesAndEdits() {
        TriangleWidget t = new TriangleWidget(0.5, 0.5, 0.75, HALF, 0.25);
        Shape s = t.outline();
        assertTrue(s.contains(0.5, 0.375), "inside, half-way up");
        assertFalse(s.contains(0.63, 0.375), "outside: the half-width at 0.375 is 0.125");
        assertTrue(s.contains(0.74, 0.74), "near the top-right corner");
        assertFalse(s.contains(0.5, 0.76), "above the top");
        assertEquals(new java.awt.geom.Rectangle2D.Double(0.25, 0, 0.5, 0.75), s.getBounds2D());
        assertEquals(List.of(new Point2D.Double(0.25, 0.75), new Point2D.Double(0.75, 0.75)), t.handles());
        TriangleWidget dragged = t.withHandle(1, 0.875, 0.5);
        assertEquals(
                new TriangleWidget(0.5, 0.75, 0.5, HALF, 0.25),
                dragged,
                "a corner sets width about the apex and height");
        assertEquals(new TriangleWidget(0.5, 0.25, 0, HALF, 0.25), t.withHandle(0, 0.375, -1), "the height stops at 0");
        assertEquals(
                new TriangleWidget(0.625, 0.5, 0.75, HALF, 0.25),
                t.translated(0.125, 0.3),
                "the apex stays at gradient 0");
        Rgba red = new Rgba(1, 0, 0, 1);
        assertEquals(new TriangleWidget(0.5, 0.5, 0.75, red, 0.25), t.withColour(red));
        assertEquals(new TriangleWidget(0.5, 0.5, 0.75, HALF, 0.75), t.withSoftness(0.75));
    }

    @Test
    void rectangleOpacityIsTheSofterOfItsTwoDirections() {
        // [0.25, 0.75] x [0, 0.5], softness 0.5: ramps 0.125 wide across, 0.125 high up
        RectangleWidget r = new RectangleWidget(0.25, 0, 0.75, 0.5, HALF, 0.5);
        assertEquals(0.5, r.opacityAt(0.5, 0.25), EPS, "full in the middle");
        assertEquals(0.25, r.opacityAt(0.25 + 0.0625, 0.25), EPS, "half-way up the left ramp");
        assertEquals(0.25, r.opacityAt(0.75 - 0.0625, 0.25), EPS, "half-way up the right ramp");
        assertEquals(0.125, r.opacityAt(0.5, 0.5 - 0.03125), EPS, "a quarter of the top ramp");
        assertEquals(0.125, r.opacityAt(0.25 + 0.0625, 0.03125), EPS, "the corner takes the softer of the two");
        assertEquals(0, r.opacityAt(0.2499, 0.25));
        assertEquals(0, r.opacityAt(0.7501, 0.25));
        assertEquals(0, r.opacityAt(0.5, 0.5001));
        assertEquals(0, r.opacityAt(0.5, -0.0001));
        assertThrows(IllegalArgumentException.class, () -> new RectangleWidget(0.5, 0, 0.4, 1, HALF, 0));
        assertThrows(IllegalArgumentException.class, () -> new RectangleWidget(0, 0.5, 1, 0.4, HALF, 0));
        new RectangleWidget(0.5, 0.5, 0.5, 0.5, HALF, 0); // a point is a valid, empty-looking rectangle
    }

    @Test
    void rectangleOutlineHandlesAndEdits() {
        RectangleWidget r = new RectangleWidget(0.25, 0.125, 0.75, 0.5, HALF, 0.5);
        assertEquals(
                new java.awt.geom.Rectangle2D.Double(0.25, 0.125, 0.5, 0.375),
                r.outline().getBounds2D());
        assertEquals(
                List.of(
                        new Point2D.Double(0.25, 0.125),
                        new Point2D.Double(0.75, 0.125),
                        new Point2D.Double(0.75, 0.5),
                        new Point2D.Double(0.25, 0.5)),
                r.handles());
        assertEquals(
                new RectangleWidget(0.25, 0.125, 0.875, 0.625, HALF, 0.5),
                r.withHandle(2, 0.875, 0.625),
                "the top-right corner moves, the bottom-left stays");
        assertEquals(
                new RectangleWidget(0, 0, 0.25, 0.5, HALF, 0.5),
                r.withHandle(1, 0, 0),
                "dragged past the opposite corner, the rectangle flips");
        assertEquals(new RectangleWidget(0.375, 0, 0.875, 0.375, HALF, 0.5), r.translated(0.125, -0.125));
        Rgba red = new Rgba(1, 0, 0, 1);
        assertEquals(new RectangleWidget(0.25, 0.125, 0.75, 0.5, red, 0.5), r.withColour(red));
        assertEquals(new RectangleWidget(0.25, 0.125, 0.75, 0.5, HALF, 0), r.withSoftness(0));
    }
}
