package tiger.render;

import java.util.stream.IntStream;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * The continuous normalized field {@code v(p)} of a volume and its gradient, in double precision, exactly as
 * docs/rendering.md sections 1–2 define them: trilinear reconstruction between voxel centres, clamped to the edge
 * voxels ({@code GL_LINEAR} with {@code GL_CLAMP_TO_EDGE} on a texture uploaded as stored), then the file's
 * rescale and {@code v = clamp((r − lo)/(hi − lo), 0, 1)}. Immutable and safe to share between threads.
 */
public final class VolumeField {
    private final int nx, ny, nz;
    private final float[] stored;
    private final double slope, intercept;
    private final ValueRange range;

    /**
     * Copies the volume's stored voxels (every voxel type is exact in a float) and fixes the range.
     * @param volume the volume
     * @param range the normalization range of {@code v}
     */
    public VolumeField(Volume volume, ValueRange range) {
        this.nx = volume.nx();
        this.ny = volume.ny();
        this.nz = volume.nz();
        this.stored = new float[Math.toIntExact(volume.voxelCount())];
        for (int n = 0; n < stored.length; n++) stored[n] = (float) volume.stored(n);
        this.slope = volume.slope();
        this.intercept = volume.intercept();
        this.range = range;
    }

    /** {@return the number of voxels along x} */
    public int nx() {
        return nx;
    }

    /** {@return the number of voxels along y} */
    public int ny() {
        return ny;
    }

    /** {@return the number of voxels along z} */
    public int nz() {
        return nz;
    }

    /**
     * {@return {@code v} at texture coordinate {@code p ∈ [0,1]³} (outside it, the edge voxels' values continue)}
     * @param px {@code p}'s x
     * @param py {@code p}'s y
     * @param pz {@code p}'s z
     */
    public double value(double px, double py, double pz) {
        double u = px * nx - 0.5, s = py * ny - 0.5, t = pz * nz - 0.5;
        int i = (int) Math.floor(u), j = (int) Math.floor(s), k = (int) Math.floor(t);
        double fx = u - i, fy = s - j, fz = t - k;
        int i0 = clamp(i, nx), i1 = clamp(i + 1, nx);
        int j0 = clamp(j, ny) * nx, j1 = clamp(j + 1, ny) * nx;
        int k0 = clamp(k, nz) * nx * ny, k1 = clamp(k + 1, nz) * nx * ny;
        double c00 = lerp(stored[i0 + j0 + k0], stored[i1 + j0 + k0], fx);
        double c10 = lerp(stored[i0 + j1 + k0], stored[i1 + j1 + k0], fx);
        double c01 = lerp(stored[i0 + j0 + k1], stored[i1 + j0 + k1], fx);
        double c11 = lerp(stored[i0 + j1 + k1], stored[i1 + j1 + k1], fx);
        double r = lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
        return range.normalize(slope * r + intercept);
    }

    /**
     * {@code |g|} at {@code p}, with {@code g} the central difference of {@code v} one voxel away along each axis,
     * in voxel-index units: {@code g_x = (v(p + (1/nx, 0, 0)) − v(p − (1/nx, 0, 0)))/2}, likewise y and z.
     * @param px {@code p}'s x, a texture coordinate
     * @param py {@code p}'s y
     * @param pz {@code p}'s z
     * @return {@code |g|}
     */
    public double gradientMagnitude(double px, double py, double pz) {
        double[] g = gradient(px, py, pz);
        return Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    }

    /**
     * {@return the gradient {@code g} itself (see {@link #gradientMagnitude}), {x, y, z}}
     * @param px {@code p}'s x, a texture coordinate
     * @param py {@code p}'s y
     * @param pz {@code p}'s z
     */
    public double[] gradient(double px, double py, double pz) {
        double dx = 1.0 / nx, dy = 1.0 / ny, dz = 1.0 / nz;
        return new double[] {
            (value(px + dx, py, pz) - value(px - dx, py, pz)) / 2,
            (value(px, py + dy, pz) - value(px, py - dy, pz)) / 2,
            (value(px, py, pz + dz) - value(px, py, pz - dz)) / 2,
        };
    }

    /**
     * {@code gmax}, the largest {@code |g|} over all voxel centres, where {@link #gradientMagnitude} reduces to the
     * grid's central difference with the edge voxels clamped; computed from the grid on each call (one pass over
     * the voxels, parallel over slices).
     * @return {@code gmax}
     */
    public double maxGradientMagnitude() {
        return IntStream.range(0, nz)
                .parallel()
                .mapToDouble(this::maxGradientMagnitudeInSlice)
                .max()
                .orElse(0);
    }

    private double maxGradientMagnitudeInSlice(int k) {
        double max = 0;
        for (int j = 0; j < ny; j++) {
            for (int i = 0; i < nx; i++) {
                double gx = (voxel(i + 1, j, k) - voxel(i - 1, j, k)) / 2;
                double gy = (voxel(i, j + 1, k) - voxel(i, j - 1, k)) / 2;
                double gz = (voxel(i, j, k + 1) - voxel(i, j, k - 1)) / 2;
                max = Math.max(max, Math.sqrt(gx * gx + gy * gy + gz * gz));
            }
        }
        return max;
    }

    /** {@code v} at the centre of voxel (i, j, k), indices clamped to the grid. */
    private double voxel(int i, int j, int k) {
        int n = clamp(i, nx) + nx * (clamp(j, ny) + ny * clamp(k, nz));
        return range.normalize(slope * stored[n] + intercept);
    }

    private static int clamp(int i, int n) {
        return i < 0 ? 0 : (i >= n ? n - 1 : i);
    }

    private static double lerp(double a, double b, double f) {
        return a + (b - a) * f;
    }
}
