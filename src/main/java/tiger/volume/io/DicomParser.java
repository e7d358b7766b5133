package tiger.volume.io;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import tiger.volume.VolumeException;

/**
 * Reads one DICOM file's header up to its Pixel Data into a {@link DicomImage}. A focused parser: it keeps the few
 * attributes a volume needs, skips everything else (sequences of defined and undefined length included), and reads
 * the uncompressed transfer syntaxes: implicit VR little endian, explicit VR little endian and explicit VR big
 * endian. A compressed syntax is refused with its name.
 */
final class DicomParser {
    private static final int PREAMBLE_BYTES = 128;
    private static final String IMPLICIT_LE = "1.2.840.10008.1.2";
    private static final String EXPLICIT_LE = "1.2.840.10008.1.2.1";
    private static final String EXPLICIT_BE = "1.2.840.10008.1.2.2";
    private static final Map<String, String> COMPRESSED = Map.of(
            "1.2.840.10008.1.2.1.99", "Deflated Explicit VR Little Endian",
            "1.2.840.10008.1.2.4.50", "JPEG Baseline", "1.2.840.10008.1.2.4.51", "JPEG Extended",
            "1.2.840.10008.1.2.4.57", "JPEG Lossless", "1.2.840.10008.1.2.4.70", "JPEG Lossless SV1",
            "1.2.840.10008.1.2.4.80", "JPEG-LS Lossless", "1.2.840.10008.1.2.4.81", "JPEG-LS Near-Lossless",
            "1.2.840.10008.1.2.4.90", "JPEG 2000 Lossless", "1.2.840.10008.1.2.4.91", "JPEG 2000",
            "1.2.840.10008.1.2.5", "RLE Lossless");
    /** Value representations whose length takes four bytes (after two reserved ones) in explicit VR. */
    private static final Set<String> LONG_VRS = Set.of("OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV");

    private static final int TRANSFER_SYNTAX = 0x00020010, SERIES_UID = 0x0020000E, INSTANCE_NUMBER = 0x00200013,
            POSITION = 0x00200032, ORIENTATION = 0x00200037, SAMPLES_PER_PIXEL = 0x00280002, FRAMES = 0x00280008,
            ROWS = 0x00280010, COLUMNS = 0x00280011, PIXEL_SPACING = 0x00280030, BITS_ALLOCATED = 0x00280100,
            PIXEL_REPRESENTATION = 0x00280103, RESCALE_INTERCEPT = 0x00281052, RESCALE_SLOPE = 0x00281053,
            SLICE_THICKNESS = 0x00180050, SPACING_BETWEEN_SLICES = 0x00180088, PIXEL_DATA = 0x7FE00010;
    private static final Set<Integer> KEPT = Set.of(TRANSFER_SYNTAX, SERIES_UID, INSTANCE_NUMBER, POSITION, ORIENTATION,
            SAMPLES_PER_PIXEL, FRAMES, ROWS, COLUMNS, PIXEL_SPACING, BITS_ALLOCATED, PIXEL_REPRESENTATION,
            RESCALE_INTERCEPT, RESCALE_SLOPE, SLICE_THICKNESS, SPACING_BETWEEN_SLICES);
    private static final int ITEM = 0xFFFEE000, ITEM_END = 0xFFFEE00D, SEQUENCE_END = 0xFFFEE0DD;
    private static final long UNDEFINED_LENGTH = 0xFFFFFFFFL;
    /** The kept attributes are short strings and numbers; a longer value is not one of theirs. */
    private static final int MAX_KEPT_BYTES = 1024;
    private static final int MAX_SEQUENCE_DEPTH = 16;

    private final Path file;
    private final InputStream in;
    private final Map<Integer, byte[]> kept = new HashMap<>();
    private long position;
    private ByteOrder order = ByteOrder.LITTLE_ENDIAN;
    private boolean explicitVr = true;
    /** The element header just read. */
    private int tag;
    private long length;

    private DicomParser(Path file, InputStream in) {
        this.file = file;
        this.in = in;
    }

    /**
     * The image in {@code file}; empty when the file is not DICOM (no {@code DICM} after the preamble) or holds no
     * pixel data (a DICOMDIR, a report).
     */
    static Optional<DicomImage> parse(Path file) throws VolumeException {
        try (InputStream in = VolumeFiles.open(file)) {
            DicomParser parser = new DicomParser(file, in);
            if (!parser.hasMagic()) return Optional.empty();
            parser.readMetaGroup();
            return parser.readDataSetToPixels() ? Optional.of(parser.image()) : Optional.empty();
        } catch (EOFException e) {
            throw new VolumeException(file, "ends inside its DICOM header (truncated?)", e);
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }

    private boolean hasMagic() throws IOException {
        byte[] start = in.readNBytes(PREAMBLE_BYTES + 4);
        position = start.length;
        return start.length == PREAMBLE_BYTES + 4
                && new String(start, PREAMBLE_BYTES, 4, StandardCharsets.ISO_8859_1).equals("DICM");
    }

    /** The file meta group (0002), always explicit VR little endian; then switches to the data set's syntax. */
    private void readMetaGroup() throws IOException, VolumeException {
        while (nextGroup() == 0x0002) {
            readElementHeader();
            keepOrSkip();
        }
        String syntax = text(TRANSFER_SYNTAX);
        if (syntax.equals(IMPLICIT_LE)) {
            explicitVr = false;
        } else if (syntax.equals(EXPLICIT_BE)) {
            order = ByteOrder.BIG_ENDIAN;
        } else if (COMPRESSED.containsKey(syntax)) {
            throw new VolumeException(file, "transfer syntax " + syntax + " (" + COMPRESSED.get(syntax) + ") is compressed;"
                    + " only uncompressed DICOM is read (decompress it first, e.g. with gdcmconv --raw)");
        } else if (!syntax.equals(EXPLICIT_LE)) {
            throw new VolumeException(file, "transfer syntax '" + syntax + "' is not supported (implicit VR little endian,"
                    + " explicit VR little or big endian)");
        }
    }

    /** Reads the data set's top-level elements up to Pixel Data; false when the file has none. */
    private boolean readDataSetToPixels() throws IOException, VolumeException {
        while (nextGroup() >= 0) {
            readElementHeader();
            if (tag == PIXEL_DATA) {
                if (length == UNDEFINED_LENGTH) throw new VolumeException(file, "pixel data is encapsulated (compressed)");
                return true;
            }
            keepOrSkip();
        }
        return false;
    }

    private void keepOrSkip() throws IOException, VolumeException {
        if (length == UNDEFINED_LENGTH) skipSequence(1);
        else if (KEPT.contains(tag) && length <= MAX_KEPT_BYTES) kept.put(tag, bytes((int) length));
        else skip(length);
    }

    /** Skips the items of a sequence of undefined length, up to its delimiter. */
    private void skipSequence(int depth) throws IOException, VolumeException {
        if (depth > MAX_SEQUENCE_DEPTH) {
            throw new VolumeException(file, "has sequences nested deeper than " + MAX_SEQUENCE_DEPTH);
        }
        while (true) {
            readElementHeader();
            if (tag == SEQUENCE_END) return;
            if (tag != ITEM) {
                throw new VolumeException(file, "has element " + tagName(tag)
                        + " where a sequence item belongs, at byte " + position);
            }
            if (length != UNDEFINED_LENGTH) {
                skip(length);
                continue;
            }
            while (true) {
                readElementHeader();
                if (tag == ITEM_END) break;
                if (length == UNDEFINED_LENGTH) skipSequence(depth + 1);
                else skip(length);
            }
        }
    }

    private void readElementHeader() throws IOException {
        int group = u16(), element = u16();
        tag = group << 16 | element;
        if (group == 0xFFFE || !explicitVr) {
            length = u32();
            return;
        }
        String vr = new String(bytes(2), StandardCharsets.ISO_8859_1);
        if (LONG_VRS.contains(vr)) {
            skip(2);
            length = u32();
        } else {
            length = u16();
        }
    }

    private DicomImage image() throws VolumeException {
        int rows = unsigned(ROWS, -1), columns = unsigned(COLUMNS, -1), bits = unsigned(BITS_ALLOCATED, -1);
        if (rows <= 0 || columns <= 0) throw new VolumeException(file, "has no valid Rows and Columns");
        if (bits != 8 && bits != 16) {
            throw new VolumeException(file, "has " + bits + " bits allocated per pixel; only 8 and 16 are read");
        }
        int samples = unsigned(SAMPLES_PER_PIXEL, 1);
        if (samples != 1) {
            throw new VolumeException(file, "has " + samples + " samples per pixel; only greyscale images are read");
        }
        double frames = number(FRAMES, 1);
        if (frames != 1) throw new VolumeException(file, "holds " + frames + " frames; only single-frame images are read");
        double slope = number(RESCALE_SLOPE, 1), intercept = number(RESCALE_INTERCEPT, 0);
        if (slope == 0 || !Double.isFinite(slope) || !Double.isFinite(intercept)) {
            throw new VolumeException(file, "has an invalid rescale: slope " + slope + ", intercept " + intercept);
        }
        double[] pixelSpacing = numbers(PIXEL_SPACING, 2);
        double sliceSpacing = number(SPACING_BETWEEN_SLICES, number(SLICE_THICKNESS, 1));
        DicomImage image = new DicomImage(file, text(SERIES_UID), (int) number(INSTANCE_NUMBER, 0),
                numbers(POSITION, 3), numbers(ORIENTATION, 6), rows, columns, bits, unsigned(PIXEL_REPRESENTATION, 0) == 1,
                pixelSpacing != null ? pixelSpacing : new double[] {1, 1}, Math.abs(sliceSpacing),
                slope, intercept, order, position);
        if (length < image.pixelBytes()) {
            throw new VolumeException(file, "pixel data holds " + length + " bytes where " + columns + "x" + rows
                    + " pixels of " + bits + " bits need " + image.pixelBytes());
        }
        return image;
    }

    /** The kept attribute as text without its padding; empty when absent. */
    private String text(int attribute) {
        byte[] value = kept.get(attribute);
        return value == null ? "" : new String(value, StandardCharsets.ISO_8859_1).replace('\0', ' ').trim();
    }

    /** A US attribute, or {@code absent}. */
    private int unsigned(int attribute, int absent) {
        byte[] value = kept.get(attribute);
        return value == null || value.length < 2 ? absent : u16(value);
    }

    /** A DS or IS attribute holding one number, or {@code absent}. */
    private double number(int attribute, double absent) throws VolumeException {
        double[] values = numbers(attribute, 1);
        return values == null ? absent : values[0];
    }

    /** A DS or IS attribute of {@code count} backslash-separated numbers; null when absent. */
    private double[] numbers(int attribute, int count) throws VolumeException {
        String text = text(attribute);
        if (text.isEmpty()) return null;
        String[] words = text.split("\\\\");
        if (words.length != count) {
            throw new VolumeException(file, tagName(attribute) + " holds '" + text + "', not " + count + " number(s)");
        }
        double[] values = new double[count];
        for (int n = 0; n < count; n++) {
            try {
                values[n] = Double.parseDouble(words[n].trim());
            } catch (NumberFormatException e) {
                throw new VolumeException(file, tagName(attribute) + " holds '" + text + "', not numbers");
            }
        }
        return values;
    }

    private static String tagName(int tag) {
        return String.format(Locale.ROOT, "(%04X,%04X)", tag >>> 16, tag & 0xFFFF);
    }

    /** The group of the next element, without consuming it; -1 at the end of the file. */
    private int nextGroup() throws IOException {
        in.mark(2);
        byte[] next = in.readNBytes(2);
        in.reset();
        return next.length < 2 ? -1 : u16(next);
    }

    private int u16() throws IOException { return u16(bytes(2)); }

    private int u16(byte[] b) {
        return order == ByteOrder.LITTLE_ENDIAN ? (b[0] & 0xFF) | (b[1] & 0xFF) << 8 : (b[0] & 0xFF) << 8 | (b[1] & 0xFF);
    }

    private long u32() throws IOException {
        long first = u16(), second = u16();
        return order == ByteOrder.LITTLE_ENDIAN ? first | second << 16 : first << 16 | second;
    }

    private byte[] bytes(int n) throws IOException {
        byte[] b = in.readNBytes(n);
        if (b.length < n) throw new EOFException();
        position += n;
        return b;
    }

    private void skip(long n) throws IOException {
        in.skipNBytes(n);
        position += n;
    }
}
