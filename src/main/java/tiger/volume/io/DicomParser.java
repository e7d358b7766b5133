package tiger.volume.io;

import java.io.BufferedInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.Consumer;
import java.util.zip.Inflater;
import java.util.zip.InflaterInputStream;
import tiger.volume.VolumeException;

/**
 * Reads one DICOM file's data set up to its Pixel Data: the attributes a volume needs ({@link DicomTags#KEPT}),
 * the sequences that hold such attributes, item by item ({@link DicomTags#SEQUENCES}), and where the pixels lie,
 * as native bytes or as encapsulated fragments. Everything else is skipped, sequences of defined and undefined
 * length included. It takes files with the 128-byte preamble and {@code DICM}, and files without it that start
 * with the meta group or straight with the data set (then implicit or explicit VR little endian, as the first
 * element's bytes say). A deflated data set is inflated on the way.
 */
final class DicomParser {
    private static final int PREAMBLE_BYTES = 128;
    /**
     * Bytes read from the file at a time: a typical header in one read, and few of the voxels that follow it, which
     * are read apart ({@link DicomSeriesReader}); elements skipped are seeked over, not read.
     */
    private static final int READ_BYTES = 8192;
    /** Value representations whose length takes four bytes (after two reserved ones) in explicit VR. */
    private static final Set<String> LONG_VRS =
            Set.of("OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV");

    private static final int ITEM = 0xFFFEE000, ITEM_END = 0xFFFEE00D, SEQUENCE_END = 0xFFFEE0DD;
    private static final long UNDEFINED_LENGTH = 0xFFFFFFFFL;
    /** The kept attributes are short strings and numbers; a longer value is not one of theirs. */
    private static final int MAX_KEPT_BYTES = 1024;
    /** Attributes that may be longer: a LUT's data (65536 words at most) and RT Dose's frame offsets. */
    private static final Map<Integer, Integer> LONG_KEPT =
            Map.of(DicomTags.LUT_DATA, 2 * 65536, DicomTags.GRID_FRAME_OFFSETS, 1 << 20);

    private static final int MAX_SEQUENCE_DEPTH = 16;
    /** More fragments than this is no image a volume can hold (a frame has at least one). */
    private static final int MAX_FRAGMENTS = 1 << 20;

    private final Path file;
    private InputStream in;
    private long position;
    private ByteOrder order = ByteOrder.LITTLE_ENDIAN;
    private boolean explicitVr = true;
    /** Where the deflate stream starts in the file, or -1; positions after it count inflated bytes. */
    private long streamStart = -1;
    /** The element header just read. */
    private int tag;

    private String vr;
    private long length;

    private DicomParser(Path file, InputStream in) {
        this.file = file;
        this.in = in;
    }

    /** The start of a file without preamble: the meta group, or a data set from group 0008, explicit or implicit. */
    enum Start {
        PREAMBLE,
        META_GROUP,
        EXPLICIT_DATA_SET,
        IMPLICIT_DATA_SET,
        NONE
    }

    /** How a file of these first bytes starts, or NONE when it is not DICOM. */
    static Start start(byte[] head) {
        if (head.length >= PREAMBLE_BYTES + 4
                && new String(head, PREAMBLE_BYTES, 4, StandardCharsets.ISO_8859_1).equals("DICM"))
            return Start.PREAMBLE;
        if (head.length < 8) return Start.NONE;
        int group = (head[0] & 0xFF) | (head[1] & 0xFF) << 8;
        int element = (head[2] & 0xFF) | (head[3] & 0xFF) << 8;
        boolean vr = Character.isUpperCase(head[4]) && Character.isUpperCase(head[5]);
        if (group == 0x0002 && element <= 0x0002 && vr) return Start.META_GROUP;
        if (group != 0x0008 || element > 0x0020) return Start.NONE;
        if (vr) return Start.EXPLICIT_DATA_SET;
        long length = (head[4] & 0xFFL) | (head[5] & 0xFFL) << 8 | (head[6] & 0xFFL) << 16 | (head[7] & 0xFFL) << 24;
        return length < 256 ? Start.IMPLICIT_DATA_SET : Start.NONE; // the short text of group 0008's first elements
    }

    /**
     * The image in {@code file}; empty when the file is not DICOM or holds no pixel data (a DICOMDIR, a report).
     * @param started receives the top-level data set before its elements are read into it, so that a caller can
     *                tell from a file that breaks off what it said before (its series)
     */
    static Optional<DicomFile> parse(Path file, Consumer<DicomElements> started) throws VolumeException {
        try (InputStream raw = VolumeFiles.open(file, READ_BYTES)) {
            DicomParser parser = new DicomParser(file, raw);
            Start start = start(parser.peek(PREAMBLE_BYTES + 4));
            if (start == Start.NONE) return Optional.empty();
            if (start == Start.PREAMBLE) parser.skip(PREAMBLE_BYTES + 4);
            DicomSyntax syntax;
            if (start == Start.PREAMBLE || start == Start.META_GROUP) {
                syntax = parser.readMetaGroup();
            } else {
                syntax = start == Start.EXPLICIT_DATA_SET ? DicomSyntax.EXPLICIT_LITTLE : DicomSyntax.IMPLICIT_LITTLE;
            }
            parser.switchTo(syntax);
            DicomElements elements = new DicomElements(file, parser.order);
            started.accept(elements);
            DicomPixelData pixels = parser.readDataSet(elements, 0, -1, true);
            return pixels == null ? Optional.empty() : Optional.of(new DicomFile(file, syntax, elements, pixels));
        } catch (EOFException e) {
            throw new VolumeException(file, "ends inside its DICOM header (truncated?)", e);
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }

    /** The file meta group (0002), always explicit VR little endian: the data set's transfer syntax. */
    private DicomSyntax readMetaGroup() throws IOException, VolumeException {
        DicomElements meta = new DicomElements(file, ByteOrder.LITTLE_ENDIAN);
        while (nextGroup() == 0x0002) {
            readElementHeader();
            if (length == UNDEFINED_LENGTH) skipSequence(1);
            else if (tag == DicomTags.TRANSFER_SYNTAX && length <= MAX_KEPT_BYTES) meta.put(tag, bytes((int) length));
            else skip(length);
        }
        String uid = meta.text(DicomTags.TRANSFER_SYNTAX);
        return uid.isEmpty() ? DicomSyntax.IMPLICIT_LITTLE : DicomSyntax.of(file, uid);
    }

    private void switchTo(DicomSyntax syntax) {
        order = syntax.order;
        explicitVr = syntax.explicitVr;
        if (syntax == DicomSyntax.DEFLATED) {
            streamStart = position;
            position = 0;
            Inflater inflater = new Inflater(true);
            in = new BufferedInputStream(new InflaterInputStream(in, inflater), 1 << 16);
        }
    }

    /**
     * Reads elements into {@code into} up to {@code end} (a position; -1: to the end of the item or file), keeping
     * the wanted ones. At the top level it stops at Pixel Data and returns where they lie; null without any.
     */
    private DicomPixelData readDataSet(DicomElements into, int depth, long end, boolean top)
            throws IOException, VolumeException {
        while (end < 0 || position < end) {
            if (top && nextGroup() < 0) return null;
            readElementHeader();
            if (tag == ITEM_END && !top) return null;
            if (top && tag == DicomTags.PIXEL_DATA) return pixelData();
            if (DicomTags.SEQUENCES.contains(tag)) {
                into.putSequence(tag, readSequence(depth + 1));
            } else if (length == UNDEFINED_LENGTH) {
                skipSequence(depth + 1);
            } else if (DicomTags.KEPT.contains(tag) && length <= LONG_KEPT.getOrDefault(tag, MAX_KEPT_BYTES)) {
                into.put(tag, bytes((int) length));
            } else {
                skip(length);
            }
        }
        return null;
    }

    /** The items of the sequence whose header was just read, of defined or undefined length. */
    private List<DicomElements> readSequence(int depth) throws IOException, VolumeException {
        if (depth > MAX_SEQUENCE_DEPTH)
            throw new VolumeException(file, "has sequences nested deeper than " + MAX_SEQUENCE_DEPTH);
        long end = length == UNDEFINED_LENGTH ? -1 : position + length;
        List<DicomElements> items = new ArrayList<>();
        while (end < 0 || position < end) {
            readElementHeader();
            if (tag == SEQUENCE_END) break;
            if (tag != ITEM) {
                throw new VolumeException(
                        file,
                        "has element " + DicomElements.tagName(tag) + " where a sequence item belongs, at byte "
                                + position);
            }
            DicomElements item = new DicomElements(file, order);
            readDataSet(item, depth, length == UNDEFINED_LENGTH ? -1 : position + length, false);
            items.add(item);
        }
        return items;
    }

    /** Where the Pixel Data whose header was just read lie: native bytes, or the fragments of an encapsulation. */
    private DicomPixelData pixelData() throws IOException, VolumeException {
        if (length != UNDEFINED_LENGTH) return DicomPixelData.nativeData(position, length, streamStart);
        if (streamStart >= 0) throw new VolumeException(file, "has encapsulated pixel data in a deflated data set");
        readElementHeader();
        if (tag != ITEM)
            throw new VolumeException(file, "encapsulated pixel data do not start with an offset table item");
        if (length % 4 != 0 || length > 4L * MAX_FRAGMENTS) {
            throw new VolumeException(file, "has a Basic Offset Table of " + length + " bytes");
        }
        long[] table = new long[(int) (length / 4)];
        for (int n = 0; n < table.length; n++) table[n] = u32();
        List<DicomPixelData.Fragment> fragments = new ArrayList<>();
        while (true) {
            long itemStart = position;
            readElementHeader();
            if (tag == SEQUENCE_END) break;
            if (tag != ITEM || length == UNDEFINED_LENGTH) {
                throw new VolumeException(
                        file, "has element " + DicomElements.tagName(tag) + " among its pixel data fragments");
            }
            if (fragments.size() == MAX_FRAGMENTS)
                throw new VolumeException(file, "has over " + MAX_FRAGMENTS + " fragments");
            fragments.add(new DicomPixelData.Fragment(itemStart, position, length));
            skip(length);
        }
        if (fragments.isEmpty()) throw new VolumeException(file, "has encapsulated pixel data without fragments");
        return DicomPixelData.encapsulated(fragments, table);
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
                throw new VolumeException(
                        file,
                        "has element " + DicomElements.tagName(tag) + " where a sequence item belongs, at byte "
                                + position);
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
            vr = null;
            length = u32();
            return;
        }
        vr = new String(bytes(2), StandardCharsets.ISO_8859_1);
        if (LONG_VRS.contains(vr)) {
            skip(2);
            length = u32();
        } else {
            length = u16();
        }
    }

    /** The group of the next element, without consuming it; -1 at the end of the file. */
    private int nextGroup() throws IOException {
        in.mark(2);
        byte[] next = in.readNBytes(2);
        in.reset();
        if (next.length < 2) return -1;
        return order == ByteOrder.LITTLE_ENDIAN
                ? (next[0] & 0xFF) | (next[1] & 0xFF) << 8
                : (next[0] & 0xFF) << 8 | (next[1] & 0xFF);
    }

    /** The first {@code n} bytes (fewer in a shorter file), not consumed. */
    private byte[] peek(int n) throws IOException {
        in.mark(n);
        byte[] head = in.readNBytes(n);
        in.reset();
        return head;
    }

    private int u16() throws IOException {
        byte[] b = bytes(2);
        return order == ByteOrder.LITTLE_ENDIAN
                ? (b[0] & 0xFF) | (b[1] & 0xFF) << 8
                : (b[0] & 0xFF) << 8 | (b[1] & 0xFF);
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
