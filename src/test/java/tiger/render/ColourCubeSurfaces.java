package tiger.render;

import tiger.examples.ColourCubeMesh;
import tiger.math.Camera;
import tiger.math.Ray;
import tiger.math.Vec3;

/**
 * The exact surface of a {@link ColourCubeMesh} (box frame = world) for the CPU reference: each ray's entry into the
 * cube by the slab test, in double, coloured as the mesh colours that point.
 */
public final class ColourCubeSurfaces implements OpaqueSurfaces {
    /** Sub-pixel rays for the silhouette test: pixel px's centre is column SUB·px + SUB/2 of a SUB-times image. */
    private static final int SUB = 129;

    private final ColourCubeMesh cube;

    /** The surface of {@code cube}, which sits in the volume box's frame with the identity model matrix. */
    public ColourCubeSurfaces(ColourCubeMesh cube) {
        this.cube = cube;
    }

    @Override
    public Hit hit(Ray ray) {
        double tIn = 0, tOut = Double.POSITIVE_INFINITY;
        for (int axis = 0; axis < 3; axis++) {
            double o = ray.origin().get(axis), d = ray.direction().get(axis);
            double lo = cube.centre().get(axis) - cube.half().get(axis),
                    hi = cube.centre().get(axis) + cube.half().get(axis);
            if (d == 0) {
                if (o < lo || o > hi) return null;
                continue;
            }
            double t1 = (lo - o) / d, t2 = (hi - o) / d;
            tIn = Math.max(tIn, Math.min(t1, t2));
            tOut = Math.min(tOut, Math.max(t1, t2));
        }
        if (!(tIn <= tOut)) return null;
        Vec3 p = ray.at(tIn);
        return new Hit(tIn, cube.colourAt(p));
    }

    /**
     * Marks the pixels whose centre lies within 1/SUB pixel of the surfaces' silhouette (a ray 1/SUB pixel away in x
     * or y hits where the centre's misses, or the other way round) and returns how many it marked that were not yet.
     */
    public static int addSilhouette(boolean[] mask, RenderSettings s, OpaqueSurfaces surfaces) {
        int w = s.width(), h = s.height(), added = 0, m = SUB / 2;
        Camera c = s.camera();
        for (int py = 0; py < h; py++) {
            for (int px = 0; px < w; px++) {
                int x = SUB * px + m, y = SUB * py + m;
                boolean centre = surfaces.hit(c.ray(x, y, SUB * w, SUB * h)) != null;
                Ray[] near = {
                    c.ray(x - 1, y, SUB * w, SUB * h),
                    c.ray(x + 1, y, SUB * w, SUB * h),
                    c.ray(x, y - 1, SUB * w, SUB * h),
                    c.ray(x, y + 1, SUB * w, SUB * h)
                };
                boolean edge = false;
                for (Ray r : near) edge |= (surfaces.hit(r) != null) != centre;
                if (edge && !mask[py * w + px]) {
                    mask[py * w + px] = true;
                    added++;
                }
            }
        }
        return added;
    }

    /** {@return a colour as the contract's 8-bit RGB pixel, {@code round(255·c)} per channel} */
    public static int rgb8(tiger.math.Rgb c) {
        return (int) Math.round(255 * c.r()) << 16 | (int) Math.round(255 * c.g()) << 8 | (int) Math.round(255 * c.b());
    }
}
