package tiger.volume.io;

import java.nio.ByteBuffer;

/**
 * DICOM's Bits Stored within Bits Allocated: the value is the low {@code stored} bits of each sample (High Bit one
 * below), the bits above it may hold anything (overlays, noise); a signed value's sign is its bit {@code stored − 1}.
 * Applied to samples as a volume holds them, little-endian: clears the bits above, or copies the sign into them.
 */
record StoredBits(int allocated, int stored, boolean signed) {
    /** Whether samples need this at all: not when every allocated bit is stored. */
    boolean needed() {
        return stored < allocated && allocated > 1;
    }

    /** Corrects the samples of {@code region} (little-endian, {@code allocated} bits each) in place. */
    void apply(ByteBuffer region) {
        int shift = 32 - stored;
        int mask = (int) ((1L << stored) - 1);
        switch (allocated) {
            case 8:
                for (int at = 0; at < region.limit(); at++) region.put(at, (byte) fix(region.get(at), shift, mask));
                break;
            case 16:
                for (int at = 0; at + 1 < region.limit(); at += 2)
                    region.putShort(at, (short) fix(region.getShort(at), shift, mask));
                break;
            case 32:
                for (int at = 0; at + 3 < region.limit(); at += 4)
                    region.putInt(at, fix(region.getInt(at), shift, mask));
                break;
            default:
                throw new AssertionError(allocated);
        }
    }

    private int fix(int sample, int shift, int mask) {
        return signed ? sample << shift >> shift : sample & mask;
    }
}
