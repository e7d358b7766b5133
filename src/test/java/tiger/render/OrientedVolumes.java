package tiger.render;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Vec3;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * Oriented test volumes (docs/rendering.md section 7): an asymmetric anatomy, so that a mirrored or turned picture
 * differs from the right one, and the affines that place it: oblique (turned 25 degrees about a skew axis, with
 * unequal spacing) and sheared. Their entries are floats, so that a NIfTI header (float32) holds them exactly.
 */
final class OrientedVolumes {
    private OrientedVolumes() {}

    /** Three blobs of different size and brightness at asymmetric places in a 14×11×9 grid, float32. */
    static Volume anatomy() {
        return SyntheticVolumes.generate(14, 11, 9, (i, j, k) -> (float) (blob(i, j, k, 3, 3, 2, 2.5, 1)
                + blob(i, j, k, 10, 7, 4, 1.8, 0.7)
                + blob(i, j, k, 6, 8, 7, 1.2, 0.45)));
    }

    private static double blob(int i, int j, int k, double ci, double cj, double ck, double radius, double peak) {
        double r2 = (i - ci) * (i - ci) + (j - cj) * (j - cj) + (k - ck) * (k - ck);
        return peak * Math.exp(-r2 / (radius * radius));
    }

    /** Turned 25 degrees about the axis (1, 2, 3), spacing 1.5 × 1 × 2.2 mm, moved by (10, −20, 30). */
    static Mat4 oblique() {
        double a = Math.toRadians(25), c = Math.cos(a), s = Math.sin(a);
        double len = Math.sqrt(14), x = 1 / len, y = 2 / len, z = 3 / len;
        double[][] r = {
            {c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s},
            {y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s},
            {z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)}
        };
        double[] spacing = {1.5, 1, 2.2}, shift = {10, -20, 30};
        double[] rows = new double[16];
        for (int row = 0; row < 3; row++) {
            for (int col = 0; col < 3; col++) rows[4 * row + col] = (float) (r[row][col] * spacing[col]);
            rows[4 * row + 3] = shift[row];
        }
        rows[15] = 1;
        return Mat4.ofRows(rows);
    }

    /** Columns (1.2, 0, 0.1), (0.5, 1, 0), (0, 0.4, 1.8): j leans towards i, k towards j, as a tilted gantry's. */
    static Mat4 sheared() {
        return Mat4.ofRows(1.2f, 0.5f, 0, -4, 0, 1, 0.4f, 5, 0.1f, 0, 1.8f, 6, 0, 0, 0, 1);
    }

    /**
     * The schemes the orientation touches, by name, at {@code size}²: shaded compositing (the normal {@code J^(−T)g})
     * with a world clip plane, a 2D TF (the gradient magnitude), MIP, and shaded isosurfaces, from a view that sees
     * all three axes foreshortened. No crop box: that is in texture coordinates, so it crops stored data, not anatomy.
     */
    static Map<String, RenderSettings> cases(int size) {
        Map<String, RenderSettings> cases = new LinkedHashMap<>();
        cases.put(
                "ftb shaded, clip plane",
                view(size)
                        .transferFunction1D(TestTransferFunctions.ramp1D())
                        .shading(Shading.DEFAULT)
                        .clipping(Clipping.NONE.withPlanes(List.of(new ClipPlane(new Vec3(0.3, 1, -0.2), 0.1))))
                        .build());
        cases.put(
                "btf 2D",
                view(size)
                        .mode(CompositingMode.BACK_TO_FRONT)
                        .transferFunction2D(TestTransferFunctions.boundaries2D())
                        .build());
        cases.put("mip", view(size).mode(CompositingMode.MIP).build());
        cases.put(
                "iso shaded",
                view(size)
                        .mode(CompositingMode.ISO)
                        .isoSurfaces(TestTransferFunctions.isoSurfaces())
                        .shading(Shading.DEFAULT)
                        .build());
        return cases;
    }

    private static RenderSettings.Builder view(int size) {
        return RenderSettings.builder(size, size).camera(Camera.defaults().withOrbit(35, 25, 2.6));
    }
}
