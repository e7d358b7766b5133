package tiger.volume.zarr;

import java.nio.ByteBuffer;
import tiger.volume.Volume;

/**
 * The next coarser level of a pyramid: each voxel the mean of a 2×2×2 block of the finer level (1 along an axis of
 * size 1), blocks at odd far edges averaging the voxels they hold; integer means round half up, so the level keeps
 * the type. Its voxel size is twice the finer one's along each halved axis. The rule of every derived pyramid level:
 * the OME-Zarr writer's and the bricked renderer's.
 */
public final class Halving {
    private Halving() {}

    /**
     * {@return the size of the halved axis of size {@code n}}
     *
     * @param n the axis's size, at least 1
     */
    public static int halved(int n) {
        return n == 1 ? 1 : (n + 1) / 2;
    }

    /**
     * {@return {@code v} halved, its spacing doubled along each halved axis}
     *
     * @param v the finer level
     */
    public static Volume halve(Volume v) {
        int fx = v.nx() == 1 ? 1 : 2, fy = v.ny() == 1 ? 1 : 2, fz = v.nz() == 1 ? 1 : 2;
        int nx = halved(v.nx()), ny = halved(v.ny()), nz = halved(v.nz());
        Volume.Builder b = Volume.builder(nx, ny, nz, v.type())
                .spacing(v.sx() * fx, v.sy() * fy, v.sz() * fz)
                .rescale(v.slope(), v.intercept());
        ByteBuffer out = b.allocate();
        java.util.stream.IntStream.range(0, nz).parallel().forEach(k -> {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    double sum = 0;
                    int count = 0;
                    for (int z = k * fz; z < Math.min(v.nz(), k * fz + fz); z++) {
                        for (int y = j * fy; y < Math.min(v.ny(), j * fy + fy); y++) {
                            for (int x = i * fx; x < Math.min(v.nx(), i * fx + fx); x++) {
                                sum += v.stored(v.index(x, y, z));
                                count++;
                            }
                        }
                    }
                    double mean = sum / count;
                    int at = (int)
                            ((i + (long) nx * (j + (long) ny * k)) * v.type().bytes());
                    Voxels.put(out, at, v.type(), v.type().isInteger() ? Math.floor(mean + 0.5) : mean);
                }
            }
        });
        return b.build();
    }
}
