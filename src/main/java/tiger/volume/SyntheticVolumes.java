package tiger.volume;

import java.nio.ByteBuffer;

/**
 * Small float32 volumes defined by formulas, with unit spacing, for tests and benchmarks whose expected pictures
 * follow from the formula rather than from a file.
 */
public final class SyntheticVolumes {
    /** The grid size at which the Marschner–Lobb signal is usually shown. */
    public static final int MARSCHNER_LOBB_SIZE = 41;

    private static final double ML_FREQUENCY = 6, ML_ALPHA = 0.25;

    private SyntheticVolumes() {}

    /** A voxel's value from its indices. */
    @FunctionalInterface
    public interface VoxelFunction {
        /**
         * {@return the value of voxel (i, j, k)}
         * @param i the x index
         * @param j the y index
         * @param k the z index
         */
        float at(int i, int j, int k);
    }

    /**
     * An {@code nx}×{@code ny}×{@code nz} float32 volume whose voxel (i, j, k) is {@code f.at(i, j, k)}.
     * @param nx the size along x
     * @param ny the size along y
     * @param nz the size along z
     * @param f the voxel values
     * @return the volume
     */
    public static Volume generate(int nx, int ny, int nz, VoxelFunction f) {
        Volume.Builder builder = Volume.builder(nx, ny, nz, VoxelType.FLOAT32);
        ByteBuffer data = builder.allocate();
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) data.putFloat(f.at(i, j, k));
            }
        }
        return builder.build();
    }

    /** {@return the Marschner–Lobb test signal on the default 41³ grid} */
    public static Volume marschnerLobb() {
        return marschnerLobb(MARSCHNER_LOBB_SIZE);
    }

    /**
     * The Marschner–Lobb signal (Marschner and Lobb 1994, f_M = 6, α = 0.25) sampled at the voxel centres
     * {@code −1 + (2i + 1)/n} of an n³ grid over [−1, 1]³:
     * {@code ρ = (1 − sin(πz/2) + α·(1 + cos(2π f_M cos(π r/2))))/(2(1 + α))} with {@code r = √(x² + y²)}.
     * @param n the grid's size along each axis
     * @return the volume
     */
    public static Volume marschnerLobb(int n) {
        return generate(n, n, n, (i, j, k) -> {
            double x = centre(i, n), y = centre(j, n), z = centre(k, n);
            double r = Math.sqrt(x * x + y * y);
            double radial = Math.cos(2 * Math.PI * ML_FREQUENCY * Math.cos(Math.PI * r / 2));
            return (float) ((1 - Math.sin(Math.PI * z / 2) + ML_ALPHA * (1 + radial)) / (2 * (1 + ML_ALPHA)));
        });
    }

    /**
     * {@return a volume whose every voxel is {@code value}}
     * @param nx the size along x
     * @param ny the size along y
     * @param nz the size along z
     * @param value every voxel's value
     */
    public static Volume constant(int nx, int ny, int nz, float value) {
        return generate(nx, ny, nz, (i, j, k) -> value);
    }

    /**
     * Voxel (bi, bj, bk) is 1, every other voxel 0.
     * @param nx the size along x
     * @param ny the size along y
     * @param nz the size along z
     * @param bi the bright voxel's x index
     * @param bj its y index
     * @param bk its z index
     * @return the volume
     */
    public static Volume brightVoxel(int nx, int ny, int nz, int bi, int bj, int bk) {
        if (bi < 0 || bi >= nx || bj < 0 || bj >= ny || bk < 0 || bk >= nz) {
            throw new IllegalArgumentException(
                    "voxel (" + bi + ", " + bj + ", " + bk + ") is outside " + nx + "x" + ny + "x" + nz);
        }
        return generate(nx, ny, nz, (i, j, k) -> i == bi && j == bj && k == bk ? 1 : 0);
    }

    /**
     * Each voxel's value is its index along {@code axis} (0 = X, 1 = Y, 2 = Z): it normalizes to {@code index/(n −
     * 1)}.
     * @param nx the size along x
     * @param ny the size along y
     * @param nz the size along z
     * @param axis 0, 1 or 2
     * @return the volume
     */
    public static Volume ramp(int nx, int ny, int nz, int axis) {
        switch (axis) {
            case 0:
                return generate(nx, ny, nz, (i, j, k) -> i);
            case 1:
                return generate(nx, ny, nz, (i, j, k) -> j);
            case 2:
                return generate(nx, ny, nz, (i, j, k) -> k);
            default:
                throw new IllegalArgumentException("axis must be 0, 1 or 2, got " + axis);
        }
    }

    /**
     * {@return an n³ grid over [−1, 1]³ whose voxels with centres within {@code radius} of the origin are 1, the rest
     * 0}
     * @param n the grid's size along each axis
     * @param radius in the grid's [−1, 1] units
     */
    public static Volume sphere(int n, double radius) {
        return generate(n, n, n, (i, j, k) -> {
            double x = centre(i, n), y = centre(j, n), z = centre(k, n);
            return x * x + y * y + z * z <= radius * radius ? 1 : 0;
        });
    }

    /** The coordinate in [−1, 1] of the centre of cell {@code i} of {@code n}. */
    private static double centre(int i, int n) {
        return -1 + (2 * i + 1) / (double) n;
    }
}
