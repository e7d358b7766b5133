package tiger.tf;

import java.awt.image.DataBuffer;

/**
 * Bits per channel of a baked TF PNG. Eight are plenty for colour; sixteen keep the small opacities of thin,
 * nearly transparent structures, which a ray adds up hundreds of times, from rounding to the same few steps.
 */
public enum PngDepth {
    /** 8 bits per channel. */
    BITS_8(8, DataBuffer.TYPE_BYTE),
    /** 16 bits per channel. */
    BITS_16(16, DataBuffer.TYPE_USHORT);

    private final int bits;
    private final int dataType;

    PngDepth(int bits, int dataType) {
        this.bits = bits;
        this.dataType = dataType;
    }

    /** {@return the bits per channel} */
    public int bits() {
        return bits;
    }

    /** {@return the largest sample, {@code 2^bits − 1}: the divisor that maps samples to [0, 1]} */
    public int maxSample() {
        return (1 << bits) - 1;
    }

    /** The {@link DataBuffer} type holding one sample. */
    int dataType() {
        return dataType;
    }
}
