package tiger.volume.io;

import java.nio.file.Path;
import tiger.volume.VolumeException;

/**
 * Sequential DCT JPEG with Huffman coding (ITU T.81 processes 1 and 2: SOF0 and SOF1) of one component at 8 or 12
 * bits, what DICOM's JPEG Baseline and Extended grey images hold; restart intervals included. The JDK's reader, which
 * ImageIO uses for these, refuses 12-bit precision. The inverse DCT is libjpeg's accurate integer one
 * ({@code jidctint.c}, "islow", as in IJG 6b and libjpeg-turbo) with its range limiting, so a frame decodes to the
 * samples libjpeg gives. Every read is bounded by the data: a segment, table, code or run that does not fit fails
 * with the byte it was found at.
 */
final class JpegDctDecoder {
    /** The natural (row-major) position of each coefficient in zigzag order. */
    private static final int[] ZIGZAG = {
        0, 1, 8, 16, 9, 2, 3, 10, 17, 24, 32, 25, 18, 11, 4, 5, 12, 19, 26, 33, 40, 48, 41, 34, 27, 20, 13, 6, 7, 14,
        21, 28, 35, 42, 49, 56, 57, 50, 43, 36, 29, 22, 15, 23, 30, 37, 44, 51, 58, 59, 52, 45, 38, 31, 39, 46, 53, 60,
        61, 54, 47, 55, 62, 63
    };
    // jidctint.c's constants: FIX(x) = round(x * 2^13)
    private static final int CONST_BITS = 13;
    private static final int FIX_0_298631336 = 2446, FIX_0_390180644 = 3196, FIX_0_541196100 = 4433;
    private static final int FIX_0_765366865 = 6270, FIX_0_899976223 = 7373, FIX_1_175875602 = 9633;
    private static final int FIX_1_501321110 = 12299, FIX_1_847759065 = 15137, FIX_1_961570560 = 16069;
    private static final int FIX_2_053119869 = 16819, FIX_2_562915447 = 20995, FIX_3_072711026 = 25172;

    private final Path file;
    private final byte[] in;
    private int at;
    private final int[][] quant = new int[4][];
    private final HuffmanTable[] dcTables = new HuffmanTable[4], acTables = new HuffmanTable[4];
    private int restartInterval;
    // the frame, once its SOF is read
    private int precision, width, height, componentId, quantTable = -1;
    // the bit reader over the entropy-coded data
    private int bitBuffer, bitCount;

    private JpegDctDecoder(Path file, byte[] jpeg) {
        this.file = file;
        this.in = jpeg;
    }

    /**
     * Whether {@code jpeg}'s frame is 12-bit sequential DCT with Huffman coding (SOF0 or SOF1), which ImageIO refuses
     * and {@link #decode} reads. Walks the segments before the first SOF; false where they do not parse.
     */
    static boolean decodesTwelveBit(byte[] jpeg) {
        int at = 2;
        if (jpeg.length < 4 || (jpeg[0] & 0xFF) != 0xFF || (jpeg[1] & 0xFF) != 0xD8) return false;
        while (at + 4 <= jpeg.length && (jpeg[at] & 0xFF) == 0xFF) {
            int marker = jpeg[at + 1] & 0xFF, length = (jpeg[at + 2] & 0xFF) << 8 | jpeg[at + 3] & 0xFF;
            if (marker == 0xFF) {
                at++;
            } else if (isStartOfFrame(marker)) {
                return (marker == 0xC0 || marker == 0xC1) && at + 4 < jpeg.length && (jpeg[at + 4] & 0xFF) == 12;
            } else {
                if (length < 2) return false;
                at += 2 + length;
            }
        }
        return false;
    }

    /**
     * The samples of the one-component JPEG frame {@code jpeg}, row-major, each 0 to 2^precision - 1.
     * @param file           named in errors
     * @param columns        the width the frame must have
     * @param rows           the height the frame must have
     * @param bitsAllocated  the bits of each stored sample: a frame of higher precision is refused
     * @throws VolumeException naming {@code file} when the data are malformed, of another JPEG process, of several
     *     components, or of another size
     */
    static int[] decode(Path file, byte[] jpeg, int columns, int rows, int bitsAllocated) throws VolumeException {
        return new JpegDctDecoder(file, jpeg).frame(columns, rows, bitsAllocated);
    }

    private int[] frame(int columns, int rows, int bitsAllocated) throws VolumeException {
        if (in.length < 2 || (in[0] & 0xFF) != 0xFF || (in[1] & 0xFF) != 0xD8) throw bad("does not start with SOI");
        at = 2;
        while (true) {
            int marker = nextMarker();
            if (marker == 0xD9) throw bad("ends (EOI) before its scan");
            if (marker == 0xD8 || marker >= 0xD0 && marker <= 0xD7) throw bad("has a stray marker " + hex(marker));
            if (marker == 0x01) continue; // TEM has no length
            int end = segmentEnd();
            if (marker == 0xC0 || marker == 0xC1) {
                startOfFrame(end, columns, rows, bitsAllocated);
            } else if (isStartOfFrame(marker)) {
                throw bad("is " + process(marker) + " (" + hex(marker) + "); only sequential DCT with Huffman coding"
                        + " (SOF0, SOF1) is decoded here; gdcmconv --raw IN OUT makes the series native");
            } else if (marker == 0xC4) {
                huffmanTables(end);
            } else if (marker == 0xDB) {
                quantTables(end);
            } else if (marker == 0xDD) {
                if (end - at != 2) throw bad("has a DRI segment of " + (end - at + 2) + " bytes, not 4");
                restartInterval = u16(at);
            } else if (marker == 0xDA) {
                return scan(end);
            }
            at = end;
        }
    }

    private static boolean isStartOfFrame(int marker) {
        return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    }

    private static String process(int marker) {
        if (marker == 0xC2 || marker == 0xC6 || marker == 0xCA || marker == 0xCE) return "progressive JPEG";
        if (marker == 0xC3 || marker == 0xC7 || marker == 0xCB || marker == 0xCF) return "lossless JPEG";
        return marker >= 0xC9 ? "arithmetic-coded JPEG" : "hierarchical JPEG";
    }

    /** The marker at {@code at} (fill bytes 0xFF skipped); {@code at} moves past it. */
    private int nextMarker() throws VolumeException {
        if (at >= in.length || (in[at] & 0xFF) != 0xFF) throw bad("has no marker at byte " + at);
        while (at < in.length && (in[at] & 0xFF) == 0xFF) at++;
        if (at >= in.length) throw bad("ends inside a marker");
        return in[at++] & 0xFF;
    }

    /** Reads a segment's length at {@code at}, moves past it, and returns where the segment ends. */
    private int segmentEnd() throws VolumeException {
        if (at + 2 > in.length) throw bad("ends inside a segment length at byte " + at);
        int length = u16(at);
        if (length < 2 || at + length > in.length)
            throw bad("has a segment of " + length + " bytes at byte " + at + " that does not fit its " + in.length
                    + " bytes");
        int end = at + length;
        at += 2;
        return end;
    }

    private void startOfFrame(int end, int columns, int rows, int bitsAllocated) throws VolumeException {
        if (quantTable >= 0) throw bad("has a second SOF");
        if (end - at < 6) throw bad("has a SOF segment too short for its header");
        precision = in[at] & 0xFF;
        height = u16(at + 1);
        width = u16(at + 3);
        int components = in[at + 5] & 0xFF;
        if (precision != 8 && precision != 12) throw bad("has " + precision + "-bit precision; DCT JPEG has 8 or 12");
        if (precision > bitsAllocated)
            throw bad("has " + precision + "-bit samples where Bits Allocated is " + bitsAllocated);
        if (components != 1) throw bad("has " + components + " components; only greyscale images are read as volumes");
        if (width != columns || height != rows)
            throw bad("is " + width + "x" + height + " where the header says " + columns + "x" + rows);
        if (end - at != 9) throw bad("has a SOF segment of " + (end - at + 2) + " bytes for one component, not 11");
        componentId = in[at + 6] & 0xFF;
        quantTable = in[at + 8] & 0xFF;
        if (quantTable > 3) throw bad("names quantization table " + quantTable + " (0 to 3)");
    }

    private void quantTables(int end) throws VolumeException {
        while (at < end) {
            int pq = (in[at] & 0xFF) >> 4, tq = in[at] & 0x0F, size = pq == 0 ? 64 : 128;
            if (pq > 1 || tq > 3) throw bad("has a DQT table " + pq + "/" + tq + " at byte " + at);
            if (at + 1 + size > end) throw bad("has a DQT table that runs past its segment at byte " + at);
            int[] table = new int[64];
            for (int k = 0; k < 64; k++) table[ZIGZAG[k]] = pq == 0 ? in[at + 1 + k] & 0xFF : u16(at + 1 + 2 * k);
            quant[tq] = table;
            at += 1 + size;
        }
    }

    private void huffmanTables(int end) throws VolumeException {
        while (at < end) {
            int tc = (in[at] & 0xFF) >> 4, th = in[at] & 0x0F;
            if (tc > 1 || th > 3) throw bad("has a DHT table " + tc + "/" + th + " at byte " + at);
            if (at + 17 > end) throw bad("has a DHT table that runs past its segment at byte " + at);
            int[] counts = new int[17];
            int total = 0;
            for (int len = 1; len <= 16; len++) total += counts[len] = in[at + len] & 0xFF;
            if (total > 256 || at + 17 + total > end)
                throw bad("has a DHT table of " + total + " codes that does" + " not fit its segment at byte " + at);
            int[] values = new int[total];
            for (int v = 0; v < total; v++) values[v] = in[at + 17 + v] & 0xFF;
            HuffmanTable table = HuffmanTable.of(counts, values);
            if (table == null) throw bad("has a DHT table with more codes than its lengths allow at byte " + at);
            (tc == 0 ? dcTables : acTables)[th] = table;
            at += 17 + total;
        }
    }

    private int[] scan(int end) throws VolumeException {
        if (quantTable < 0) throw bad("has a scan before its SOF");
        if (end - at != 6 || (in[at] & 0xFF) != 1) throw bad("has a scan of other than its one component");
        int tables = in[at + 2] & 0xFF, ss = in[at + 3] & 0xFF, se = in[at + 4] & 0xFF, approx = in[at + 5] & 0xFF;
        if ((in[at + 1] & 0xFF) != componentId) throw bad("scans component " + (in[at + 1] & 0xFF) + ", not its own");
        if (ss != 0 || se != 63 || approx != 0) {
            throw bad("has a scan of coefficients " + ss + " to " + se + " (approximation " + hex(approx)
                    + ") in a sequential frame, which scans 0 to 63 at once");
        }
        if (tables >> 4 > 3 || (tables & 15) > 3) throw bad("names Huffman tables " + hex(tables) + " (0 to 3)");
        HuffmanTable dc = dcTables[tables >> 4], ac = acTables[tables & 15];
        int[] q = quant[quantTable];
        if (dc == null || ac == null || q == null) throw bad("scans with a Huffman or quantization table not defined");
        at = end;
        int blocksX = (width + 7) / 8, blocks = blocksX * ((height + 7) / 8);
        // a block takes two codes of at least one bit each (DC, end of block): checked before allocating by the size
        if (blocks > 4L * (in.length - at) || (long) width * height > Integer.MAX_VALUE)
            throw bad(
                    "of " + width + "x" + height + " pixels has " + (in.length - at) + " bytes of coded data, too few");
        int[] samples = new int[width * height], coefficients = new int[64], workspace = new int[64];
        int predictor = 0;
        for (int b = 0, restart = 0; b < blocks; b++) {
            if (restartInterval > 0 && b > 0 && b % restartInterval == 0) {
                restart(restart);
                restart = (restart + 1) & 7;
                predictor = 0;
            }
            java.util.Arrays.fill(coefficients, 0);
            predictor += extend(dc.decode(this), "DC");
            coefficients[0] = (short) predictor; // libjpeg keeps coefficients as 16 bits
            for (int k = 1; k < 64; ) {
                int rs = ac.decode(this), run = rs >> 4, size = rs & 15;
                if (size == 0) {
                    if (run != 15) break; // end of block
                    k += 16;
                } else {
                    k += run;
                    if (k > 63) throw bad("has an AC run past its block's 64 coefficients near byte " + at);
                    coefficients[ZIGZAG[k++]] = (short) extend(size, "AC");
                }
            }
            inverseDct(coefficients, q, workspace, samples, b % blocksX * 8, b / blocksX * 8);
        }
        return samples;
    }

    /** Reads a coefficient of {@code size} bits (T.81 F.2.2.1's RECEIVE and EXTEND). */
    private int extend(int size, String kind) throws VolumeException {
        if (size > 15) throw bad("has a " + kind + " coefficient of category " + size + " near byte " + at);
        if (size == 0) return 0;
        int v = bits(size);
        return v < 1 << (size - 1) ? v - (1 << size) + 1 : v;
    }

    /** Skips to the byte boundary and past RST{@code n}, which must come next. */
    private void restart(int n) throws VolumeException {
        bitCount = 0;
        if (at + 2 > in.length || (in[at] & 0xFF) != 0xFF || (in[at + 1] & 0xFF) != 0xD0 + n)
            throw bad("lacks restart marker RST" + n + " at byte " + at);
        at += 2;
    }

    /** The next bit of the entropy-coded data; stuffed zero bytes are skipped, and a marker ends the data. */
    int bit() throws VolumeException {
        if (bitCount == 0) {
            if (at >= in.length) throw bad("ends inside its entropy-coded data");
            int b = in[at] & 0xFF;
            if (b == 0xFF) {
                if (at + 1 >= in.length || in[at + 1] != 0)
                    throw bad("has a marker inside its entropy-coded data at byte " + at);
                at++;
            }
            at++;
            bitBuffer = b;
            bitCount = 8;
        }
        return bitBuffer >> --bitCount & 1;
    }

    private int bits(int n) throws VolumeException {
        int v = 0;
        for (int i = 0; i < n; i++) v = v << 1 | bit();
        return v;
    }

    /**
     * jidctint.c's jpeg_idct_islow on one block: dequantizes, transforms columns then rows, and writes the part of
     * the 8x8 block at {@code (x0, y0)} that lies in the image, range-limited as libjpeg does.
     */
    private void inverseDct(int[] coef, int[] q, int[] ws, int[] out, int x0, int y0) {
        int pass1 = precision == 8 ? 2 : 1;
        for (int c = 0; c < 8; c++) {
            boolean acZero = true;
            for (int r = 1; r < 8 && acZero; r++) acZero = coef[8 * r + c] == 0;
            if (acZero) {
                int dc = coef[c] * q[c] << pass1;
                for (int r = 0; r < 8; r++) ws[8 * r + c] = dc;
                continue;
            }
            idct1d(
                    coef[c] * q[c],
                    coef[8 + c] * q[8 + c],
                    coef[16 + c] * q[16 + c],
                    coef[24 + c] * q[24 + c],
                    coef[32 + c] * q[32 + c],
                    coef[40 + c] * q[40 + c],
                    coef[48 + c] * q[48 + c],
                    coef[56 + c] * q[56 + c],
                    ws,
                    c,
                    8,
                    CONST_BITS - pass1);
        }
        int[] row = new int[8];
        int shift = CONST_BITS + pass1 + 3;
        for (int r = 0; r < 8 && y0 + r < height; r++) {
            int w = 8 * r;
            boolean acZero = true;
            for (int c = 1; c < 8 && acZero; c++) acZero = ws[w + c] == 0;
            if (acZero) {
                java.util.Arrays.fill(row, descale(ws[w], pass1 + 3));
            } else {
                idct1d(
                        ws[w], ws[w + 1], ws[w + 2], ws[w + 3], ws[w + 4], ws[w + 5], ws[w + 6], ws[w + 7], row, 0, 1,
                        shift);
            }
            for (int c = 0; c < 8 && x0 + c < width; c++) out[(y0 + r) * width + x0 + c] = rangeLimit(row[c]);
        }
    }

    /** One 8-point pass of jpeg_idct_islow: writes {@code out[first + k * stride]}, descaled by {@code shift}. */
    private static void idct1d(
            int d0,
            int d1,
            int d2,
            int d3,
            int d4,
            int d5,
            int d6,
            int d7,
            int[] out,
            int first,
            int stride,
            int shift) {
        // even part
        int z1 = (d2 + d6) * FIX_0_541196100;
        int tmp2 = z1 + d6 * -FIX_1_847759065, tmp3 = z1 + d2 * FIX_0_765366865;
        int tmp0 = (d0 + d4) << CONST_BITS, tmp1 = (d0 - d4) << CONST_BITS;
        int tmp10 = tmp0 + tmp3, tmp13 = tmp0 - tmp3, tmp11 = tmp1 + tmp2, tmp12 = tmp1 - tmp2;
        // odd part
        tmp0 = d7;
        tmp1 = d5;
        tmp2 = d3;
        tmp3 = d1;
        z1 = tmp0 + tmp3;
        int z2 = tmp1 + tmp2, z3 = tmp0 + tmp2, z4 = tmp1 + tmp3;
        int z5 = (z3 + z4) * FIX_1_175875602;
        tmp0 *= FIX_0_298631336;
        tmp1 *= FIX_2_053119869;
        tmp2 *= FIX_3_072711026;
        tmp3 *= FIX_1_501321110;
        z1 *= -FIX_0_899976223;
        z2 *= -FIX_2_562915447;
        z3 = z3 * -FIX_1_961570560 + z5;
        z4 = z4 * -FIX_0_390180644 + z5;
        tmp0 += z1 + z3;
        tmp1 += z2 + z4;
        tmp2 += z2 + z3;
        tmp3 += z1 + z4;
        out[first] = descale(tmp10 + tmp3, shift);
        out[first + 7 * stride] = descale(tmp10 - tmp3, shift);
        out[first + stride] = descale(tmp11 + tmp2, shift);
        out[first + 6 * stride] = descale(tmp11 - tmp2, shift);
        out[first + 2 * stride] = descale(tmp12 + tmp1, shift);
        out[first + 5 * stride] = descale(tmp12 - tmp1, shift);
        out[first + 3 * stride] = descale(tmp13 + tmp0, shift);
        out[first + 4 * stride] = descale(tmp13 - tmp0, shift);
    }

    private static int descale(int x, int n) {
        return (x + (1 << (n - 1))) >> n;
    }

    /**
     * libjpeg's post-IDCT range limit: the value is taken modulo 4 * 2^precision as a signed number (its RANGE_MASK
     * table lookup), then level-shifted and clamped to 0..2^precision - 1.
     */
    private int rangeLimit(int v) {
        int levels = 1 << precision, x = v & (4 * levels - 1);
        if (x >= 2 * levels) x -= 4 * levels;
        return Math.max(0, Math.min(levels - 1, x + levels / 2));
    }

    private int u16(int i) {
        return (in[i] & 0xFF) << 8 | in[i + 1] & 0xFF;
    }

    private static String hex(int b) {
        return String.format("0x%02X", b);
    }

    VolumeException bad(String problem) {
        return new VolumeException(file, "JPEG frame " + problem);
    }
}
