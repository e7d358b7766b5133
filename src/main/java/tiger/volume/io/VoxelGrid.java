package tiger.volume.io;

import java.nio.file.Path;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/** Dims, voxel type and spacing as a header states them, checked so that a buffer may be allocated from them. */
record VoxelGrid(int nx, int ny, int nz, VoxelType type, double sx, double sy, double sz) {
    /** The most bytes one direct buffer holds. */
    static final long MAX_BYTES = Integer.MAX_VALUE;

    /**
     * @throws VolumeException naming {@code file} if a dim is not positive, the voxels would not fit one buffer,
     *                         or a spacing is not positive and finite
     */
    static VoxelGrid checked(Path file, long nx, long ny, long nz, VoxelType type, double sx, double sy, double sz)
            throws VolumeException {
        return checked(file.toString(), nx, ny, nz, type, sx, sy, sz);
    }

    /** As {@link #checked(Path, long, long, long, VoxelType, double, double, double)}, naming a file or URL. */
    static VoxelGrid checked(String file, long nx, long ny, long nz, VoxelType type, double sx, double sy, double sz)
            throws VolumeException {
        String dims = nx + "x" + ny + "x" + nz;
        if (nx <= 0 || ny <= 0 || nz <= 0)
            throw new VolumeException(file, "dims " + dims + " must all be positive", null);
        long bytes = type.bytes();
        for (long n : new long[] {nx, ny, nz}) {
            if (bytes > MAX_BYTES / n) {
                throw new VolumeException(
                        file, "dims " + dims + " of " + type.label() + " exceed the 2 GiB a volume may hold", null);
            }
            bytes *= n;
        }
        for (double s : new double[] {sx, sy, sz}) {
            if (!(s > 0) || Double.isInfinite(s)) {
                throw new VolumeException(
                        file, "spacing " + sx + "x" + sy + "x" + sz + " must be positive and finite", null);
            }
        }
        return new VoxelGrid((int) nx, (int) ny, (int) nz, type, sx, sy, sz);
    }

    /** The points along one axis of a VTK extent {@code from..to}, both included; 0 when that overflows. */
    static long extentPoints(long from, long to) {
        try {
            return Math.addExact(Math.subtractExact(to, from), 1);
        } catch (ArithmeticException e) {
            return 0;
        }
    }

    long voxelCount() {
        return (long) nx * ny * nz;
    }

    long byteCount() {
        return voxelCount() * type.bytes();
    }

    long sliceBytes() {
        return (long) nx * ny * type.bytes();
    }

    /** For messages: {@code 64x64x93 int16}. */
    @Override
    public String toString() {
        return nx + "x" + ny + "x" + nz + " " + type.label();
    }
}
