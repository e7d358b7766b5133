package tiger.render;

import tiger.core.PixelRect;
import tiger.math.Vec3;

/**
 * The pixels whose rays can reach a box, so that the ray pass does no work for the others: the bounding rectangle of
 * the box's eight corners projected with the frame's rays, widened by {@link #MARGIN} pixels. A pixel's ray goes
 * through its centre, and the corners' projection bounds the box's (it is convex), so a centre outside the
 * rectangle has a ray that misses the box and would show the background; the margin covers the rounding of the
 * float rays. When the box reaches behind the eye every pixel may see it, and the rectangle is the whole image.
 * <p>
 * The rays are those of {@link VolumeRenderer}, affine in the pixel's NDC {@code (x, y)}: origin
 * {@code o0 + x·o1 + y·o2}, direction {@code d0 + x·d1 + y·d2}, with {@code d0} the unit view direction and the
 * other terms orthogonal to it.
 */
final class ScreenFootprint {
    /** Pixels added on each side. */
    static final int MARGIN = 2;

    private ScreenFootprint() {}

    /**
     * The pixels of a {@code w}×{@code h} image whose rays may meet the box with these eight corners (in the rays'
     * frame; a parallelepiped, as an affine places a volume, is as convex as a box).
     *
     * @param origin the rays' origin terms {@code o0, o1, o2}
     * @param direction the rays' direction terms {@code d0, d1, d2}
     * @param eyeDistance the eye's distance from {@code o0} against {@code d0}, for a perspective camera
     * @param orthographic whether the rays are parallel
     */
    static PixelRect of(
            Vec3[] origin, Vec3[] direction, double eyeDistance, boolean orthographic, Vec3[] corners, int w, int h) {
        double minX = Double.POSITIVE_INFINITY, maxX = Double.NEGATIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        Vec3 eye = origin[0].minus(direction[0].times(eyeDistance));
        for (Vec3 p : corners) {
            double x, y;
            if (orthographic) {
                Vec3 q = p.minus(origin[0]);
                x = q.dot(origin[1]) / origin[1].dot(origin[1]);
                y = q.dot(origin[2]) / origin[2].dot(origin[2]);
            } else {
                Vec3 q = p.minus(eye);
                double depth = q.dot(direction[0]);
                // a corner at or behind the eye: the box may fill any part of the view
                if (!(depth > 1e-9 * eyeDistance)) return new PixelRect(0, 0, w, h);
                x = q.dot(direction[1]) / (depth * direction[1].dot(direction[1]));
                y = q.dot(direction[2]) / (depth * direction[2].dot(direction[2]));
            }
            minX = Math.min(minX, x);
            maxX = Math.max(maxX, x);
            minY = Math.min(minY, y);
            maxY = Math.max(maxY, y);
        }
        // pixel i's centre is at NDC (i + 1/2)/w·2 − 1
        int x0 = clamp(Math.floor((minX + 1) / 2 * w - 0.5) - MARGIN, w);
        int x1 = clamp(Math.ceil((maxX + 1) / 2 * w - 0.5) + MARGIN + 1, w);
        int y0 = clamp(Math.floor((minY + 1) / 2 * h - 0.5) - MARGIN, h);
        int y1 = clamp(Math.ceil((maxY + 1) / 2 * h - 0.5) + MARGIN + 1, h);
        return new PixelRect(x0, y0, Math.max(0, x1 - x0), Math.max(0, y1 - y0));
    }

    private static int clamp(double v, int size) {
        return (int) Math.max(0, Math.min(size, v));
    }
}
