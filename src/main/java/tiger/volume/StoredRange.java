package tiger.volume;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.ShortBuffer;

/**
 * The smallest and largest stored value of some voxels, NaN and infinities refused. {@link Volume.Builder#build}
 * scans for it; a reader that has each part of the voxels in cache as it copies them scans there instead, part by
 * part, and hands the merged range to {@link Volume.Builder#storedRange}, so the voxels are not read twice.
 */
public final class StoredRange {
    /** Voxels read per step: large enough to amortize the bulk copy, small enough to stay in cache. */
    private static final int CHUNK = 1 << 14;

    private final double lo, hi;

    private StoredRange(double lo, double hi) {
        this.lo = lo;
        this.hi = hi;
    }

    /**
     * Scans {@code count} voxels from linear index {@code first} on.
     * @param data the voxels, little-endian, voxel 0 at byte 0 (its position and limit are not used)
     * @param type their type
     * @param first the first voxel's linear index
     * @param count how many voxels; 0 gives the empty range
     * @return their range
     * @throws IllegalArgumentException naming the first NaN or infinite voxel
     */
    public static StoredRange scan(ByteBuffer data, VoxelType type, long first, long count) {
        ByteBuffer view = data.duplicate().order(ByteOrder.LITTLE_ENDIAN);
        return type.isInteger() && type.bytes() <= 2
                ? integers(view, type, first, count)
                : wide(view, type, first, count);
    }

    /** {@return the range of no voxels, which any merge replaces} */
    public static StoredRange empty() {
        return new StoredRange(Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY);
    }

    /**
     * {@return the range of both sets of voxels}
     * @param other the other set's range
     */
    public StoredRange merge(StoredRange other) {
        return new StoredRange(Math.min(lo, other.lo), Math.max(hi, other.hi));
    }

    /** {@return the smallest stored value; +infinity when empty} */
    public double lo() {
        return lo;
    }

    /** {@return the largest stored value; -infinity when empty} */
    public double hi() {
        return hi;
    }

    /**
     * 8- and 16-bit voxels, read in bulk into a small array and compared as ints: no NaN to look for, and several
     * times faster than converting each to a float. The comparisons branch, since a new extreme is rare.
     */
    private static StoredRange integers(ByteBuffer data, VoxelType type, long first, long count) {
        int min = Integer.MAX_VALUE, max = Integer.MIN_VALUE;
        boolean wide = type.bytes() == 2, unsigned = type == VoxelType.UINT8 || type == VoxelType.UINT16;
        int mask = unsigned ? (wide ? 0xFFFF : 0xFF) : -1;
        data.position(Math.toIntExact(first * type.bytes()));
        ShortBuffer shorts = wide ? data.asShortBuffer() : null;
        short[] s = wide ? new short[(int) Math.min(CHUNK, count)] : null;
        byte[] b = wide ? null : new byte[(int) Math.min(CHUNK, count)];
        for (long done = 0; done < count; done += CHUNK) {
            int n = (int) Math.min(CHUNK, count - done);
            if (wide) {
                shorts.get(s, 0, n);
                for (int v = 0; v < n; v++) {
                    int x = s[v] & mask;
                    if (x < min) min = x;
                    if (x > max) max = x;
                }
            } else {
                data.get(b, 0, n);
                for (int v = 0; v < n; v++) {
                    int x = b[v] & mask;
                    if (x < min) min = x;
                    if (x > max) max = x;
                }
            }
        }
        return count == 0 ? empty() : new StoredRange(min, max);
    }

    /** 32-bit integer, float32 and float64 voxels, exactly, refusing the non-finite. */
    private static StoredRange wide(ByteBuffer data, VoxelType type, long first, long count) {
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        int at = Math.toIntExact(first * type.bytes());
        for (long n = 0; n < count; n++, at += type.bytes()) {
            double s;
            switch (type) {
                case FLOAT64 -> s = data.getDouble(at);
                case FLOAT32 -> s = data.getFloat(at);
                case INT32 -> s = data.getInt(at);
                default -> s = data.getInt(at) & 0xFFFFFFFFL;
            }
            if (!Double.isFinite(s)) {
                throw new IllegalArgumentException("voxel " + (first + n) + " is " + s
                        + " (non-finite values need replacement: --replace-nan VALUE)");
            }
            if (s < lo) lo = s;
            if (s > hi) hi = s;
        }
        return new StoredRange(lo, hi);
    }
}
