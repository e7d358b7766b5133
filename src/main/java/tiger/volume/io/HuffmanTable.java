package tiger.volume.io;

import tiger.volume.VolumeException;

/**
 * A JPEG Huffman table (ITU T.81 annex C and F.2.2.3): canonical codes of 1 to 16 bits, decoded a bit at a time
 * against the largest code of each length, so a code is found within 16 bits or the data are refused.
 */
final class HuffmanTable {
    private final int[] maxCode = new int[17], valueOffset = new int[17];
    private final int[] values;

    private HuffmanTable(int[] values) {
        this.values = values;
    }

    /**
     * The table of {@code counts[len]} codes of each length 1..16, whose symbols are {@code values} in code order;
     * null when the counts overflow their lengths (more codes than {@code 2^len} allows).
     */
    static HuffmanTable of(int[] counts, int[] values) {
        HuffmanTable t = new HuffmanTable(values);
        int code = 0, k = 0;
        for (int len = 1; len <= 16; len++) {
            t.valueOffset[len] = k - code;
            code += counts[len];
            k += counts[len];
            if (code > 1 << len) return null;
            t.maxCode[len] = counts[len] == 0 ? -1 : code - 1;
            code <<= 1;
        }
        return t;
    }

    /** The next symbol read by {@code bits}; a bit pattern that is no code within 16 bits is refused. */
    int decode(JpegDctDecoder bits) throws VolumeException {
        int code = 0;
        for (int len = 1; len <= 16; len++) {
            code = code << 1 | bits.bit();
            if (code <= maxCode[len]) return values[valueOffset[len] + code];
        }
        throw bits.bad("has a bit pattern that is no Huffman code");
    }
}
