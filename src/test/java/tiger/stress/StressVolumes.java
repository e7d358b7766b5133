package tiger.stress;

import java.nio.ByteBuffer;
import java.util.SplittableRandom;
import tiger.math.Camera;
import tiger.volume.SyntheticVolumes.VoxelFunction;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/** Volumes of any voxel type, shape and spacing for the stress cases, built from a formula. */
final class StressVolumes {
    /**
     * For a 1×1 image: one orthographic ray along −x through the box's centre, crossing a {@link #rodCube} from end
     * to end over n reference steps, or any cube box over its width.
     */
    static final Camera ALONG_X = Camera.defaults().withOrbit(90, 0, 3).withOrthographic(1.2);

    private StressVolumes() {}

    /**
     * A builder of an {@code nx}×{@code ny}×{@code nz} volume of {@code type} whose voxel (i, j, k) holds
     * {@code f.at(i, j, k)} (a float holds every value of the integer types exactly), with unit spacing until the
     * caller sets another.
     */
    static Volume.Builder filled(VoxelType type, int nx, int ny, int nz, VoxelFunction f) {
        Volume.Builder builder = Volume.builder(nx, ny, nz, type);
        ByteBuffer data = builder.allocate();
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    float v = f.at(i, j, k);
                    switch (type) {
                        case UINT8:
                        case INT8:
                            data.put((byte) v);
                            break;
                        case UINT16:
                        case INT16:
                            data.putShort((short) v);
                            break;
                        default:
                            data.putFloat(v);
                    }
                }
            }
        }
        return builder;
    }

    /**
     * An {@code n}×1×1 float volume with spacing (1, n, n): a cube whose reference step is δ = 1/n, as fine as a
     * texture n texels wide allows, so that a ray along x crosses n reference steps.
     */
    static Volume rodCube(int n, VoxelFunction f) {
        return filled(VoxelType.FLOAT32, n, 1, 1, f).spacing(1, n, n).build();
    }

    /** Pseudo-random values uniform in [lo, hi), the same for the same seed and voxel, whole numbers if asked. */
    static VoxelFunction random(long seed, double lo, double hi, boolean whole) {
        return (i, j, k) -> {
            double u = new SplittableRandom(seed ^ (i * 73856093L) ^ (j * 19349663L) ^ (k * 83492791L)).nextDouble();
            double v = lo + u * (hi - lo);
            return (float) (whole ? Math.floor(v) : v);
        };
    }

    /** {@code f} with voxel (0, 0, 0) set to {@code lowest} and voxel (1, 0, 0) to {@code highest}. */
    static VoxelFunction withExtremes(float lowest, float highest, VoxelFunction f) {
        return (i, j, k) -> j == 0 && k == 0 && i < 2 ? (i == 0 ? lowest : highest) : f.at(i, j, k);
    }
}
