package tiger.volume;

import java.util.concurrent.atomic.AtomicLongArray;

/**
 * Counts of voxels over (normalized value, normalized gradient magnitude), the backdrop a 2D transfer function is
 * painted on: value bins across, gradient bins up, {@code y = |g|/gmax} as docs/rendering.md section 2 defines it at
 * voxel centres. Two parallel passes over the slices ({@code gmax}, then the counts); nothing per voxel is kept.
 */
public final class JointHistogram {
    private JointHistogram() {}

    /**
     * {@code counts[valueBin][gradientBin]}, bin 0 at value 0 and at gradient magnitude 0.
     * @param volume the volume
     * @param range the value range it is normalized with
     * @param valueBins bins across the value axis
     * @param gradientBins bins up the gradient axis
     * @param progress where progress goes and cancellation comes from
     * @return the counts
     */
    public static long[][] compute(
            Volume volume, ValueRange range, int valueBins, int gradientBins, TaskProgress progress) {
        if (valueBins <= 0 || gradientBins <= 0) {
            throw new IllegalArgumentException("bins must be positive, got " + valueBins + "x" + gradientBins);
        }
        double gmax = GradientVolume.maxMagnitude(volume, range, progress);
        AtomicLongArray counts = new AtomicLongArray(valueBins * gradientBins);
        GradientVolume.forEachSlice(volume, range, "joint histogram", progress, (k, below, slice, above) -> {
            long[] local = new long[valueBins * gradientBins];
            double[] g = new double[3];
            int nx = volume.nx(), ny = volume.ny();
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    double y = gmax == 0 ? 0 : GradientVolume.gradient(below, slice, above, i, j, nx, ny, g) / gmax;
                    int vb = Math.min(valueBins - 1, (int) (slice[j * nx + i] * valueBins));
                    int gb = Math.min(gradientBins - 1, (int) (y * gradientBins));
                    local[vb * gradientBins + gb]++;
                }
            }
            for (int b = 0; b < local.length; b++) if (local[b] != 0) counts.addAndGet(b, local[b]);
        });
        long[][] out = new long[valueBins][gradientBins];
        for (int v = 0; v < valueBins; v++) {
            for (int gb = 0; gb < gradientBins; gb++) out[v][gb] = counts.get(v * gradientBins + gb);
        }
        return out;
    }
}
