package tiger.volume;

import java.nio.ByteBuffer;
import tiger.math.Mat4;
import tiger.math.Vec3;

/**
 * Oriented test volumes (docs/rendering.md section 7): an asymmetric anatomy, so that a mirrored or turned picture
 * differs from the right one; the affines that place it, oblique (turned 25 degrees about a skew axis, with unequal
 * spacing) and sheared, their entries floats so that a NIfTI header (float32) holds them exactly; and the same
 * anatomy stored another way, its axes permuted and reversed and its affine updated to match.
 */
public final class OrientedAnatomy {
    private OrientedAnatomy() {}

    /** Three blobs of different size and brightness at asymmetric places in a 14×11×9 grid, 0 to 1000, int16. */
    public static Volume anatomy() {
        Volume.Builder builder = Volume.builder(14, 11, 9, VoxelType.INT16);
        ByteBuffer data = builder.allocate();
        for (int k = 0; k < 9; k++) {
            for (int j = 0; j < 11; j++) {
                for (int i = 0; i < 14; i++) {
                    double v = blob(i, j, k, 3, 3, 2, 2.5, 1)
                            + blob(i, j, k, 10, 7, 4, 1.8, 0.7)
                            + blob(i, j, k, 6, 8, 7, 1.2, 0.45);
                    data.putShort((short) Math.round(1000 * v));
                }
            }
        }
        return builder.build();
    }

    private static double blob(int i, int j, int k, double ci, double cj, double ck, double radius, double peak) {
        double r2 = (i - ci) * (i - ci) + (j - cj) * (j - cj) + (k - ck) * (k - ck);
        return peak * Math.exp(-r2 / (radius * radius));
    }

    /** Turned 25 degrees about the axis (1, 2, 3), spacing 1.5 × 1 × 2.2 mm, moved by (10, −20, 30). */
    public static Mat4 oblique() {
        double a = Math.toRadians(25), c = Math.cos(a), s = Math.sin(a);
        Vec3 u = new Vec3(1, 2, 3).normalized();
        double x = u.x(), y = u.y(), z = u.z();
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
    public static Mat4 sheared() {
        return Mat4.ofRows(1.2f, 0.5f, 0, -4, 0, 1, 0.4f, 5, 0.1f, 0, 1.8f, 6, 0, 0, 0, 1);
    }

    /**
     * Stores {@code v}'s voxels with new axis {@code a} running along old axis {@code axes[a]}, backwards where
     * {@code reversed[a]}; the affine is {@code v}'s times the map from new index to old, the spacing its columns'
     * lengths, the voxel type and rescale {@code v}'s.
     */
    public static Volume reordered(Volume v, int[] axes, boolean[] reversed) {
        Mat4 affine = v.affine().orElseThrow(() -> new IllegalArgumentException("no affine to update: " + v));
        int[] oldSize = {v.nx(), v.ny(), v.nz()}, size = new int[3];
        double[] newToOld = new double[16];
        newToOld[15] = 1;
        for (int a = 0; a < 3; a++) {
            size[a] = oldSize[axes[a]];
            newToOld[4 * axes[a] + a] = reversed[a] ? -1 : 1;
            newToOld[4 * axes[a] + 3] = reversed[a] ? size[a] - 1 : 0;
        }
        Mat4 placed = affine.times(Mat4.ofRows(newToOld));
        Volume.Builder builder = Volume.builder(size[0], size[1], size[2], v.type())
                .spacing(column(placed, 0), column(placed, 1), column(placed, 2))
                .rescale(v.slope(), v.intercept());
        ByteBuffer in = v.data(), out = builder.allocate();
        int bytes = v.type().bytes();
        int[] q = new int[3], p = new int[3];
        for (q[2] = 0; q[2] < size[2]; q[2]++) {
            for (q[1] = 0; q[1] < size[1]; q[1]++) {
                for (q[0] = 0; q[0] < size[0]; q[0]++) {
                    for (int a = 0; a < 3; a++) p[axes[a]] = reversed[a] ? size[a] - 1 - q[a] : q[a];
                    int at = (int) v.index(p[0], p[1], p[2]) * bytes;
                    for (int b = 0; b < bytes; b++) out.put(in.get(at + b));
                }
            }
        }
        return builder.build().withAffine(placed);
    }

    private static double column(Mat4 m, int a) {
        return new Vec3(m.get(0, a), m.get(1, a), m.get(2, a)).length();
    }
}
