package tiger.render;

import tiger.examples.ColourCubeMesh;
import tiger.math.Ray;
import tiger.math.Vec3;

/**
 * The exact surface of a {@link ColourCubeMesh} (box frame = world) for the CPU reference: each ray's entry into the
 * cube by the slab test, in double, coloured as the mesh colours that point.
 */
final class ColourCubeSurfaces implements OpaqueSurfaces {
    private final ColourCubeMesh cube;

    ColourCubeSurfaces(ColourCubeMesh cube) {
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
}
