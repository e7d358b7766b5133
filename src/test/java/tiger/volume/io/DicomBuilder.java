package tiger.volume.io;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.zip.Deflater;

/**
 * Test-only DICOM data set writer: elements, sequences of undefined length, native or encapsulated pixel data, in
 * implicit or explicit VR and either byte order; and whole files, with or without the preamble, deflated when the
 * syntax says so.
 */
final class DicomBuilder {
    static final String DEFLATED = "1.2.840.10008.1.2.1.99";

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final boolean explicit;
    private final ByteOrder order;

    DicomBuilder(boolean explicit, ByteOrder order) {
        this.explicit = explicit;
        this.order = order;
    }

    /** An explicit VR little endian data set, the encoding of every compressed syntax. */
    static DicomBuilder explicitLittle() {
        return new DicomBuilder(true, ByteOrder.LITTLE_ENDIAN);
    }

    DicomBuilder element(int tag, String vr, byte[] value) {
        header(tag >>> 16, tag & 0xFFFF, vr, value.length);
        out.writeBytes(value);
        return this;
    }

    DicomBuilder text(int tag, String vr, String value) {
        return element(tag, vr, text(value));
    }

    DicomBuilder us(int tag, int... values) {
        ByteBuffer b = ByteBuffer.allocate(2 * values.length).order(order);
        for (int v : values) b.putShort((short) v);
        return element(tag, "US", b.array());
    }

    /** A sequence of undefined length whose items are of undefined length. */
    DicomBuilder sequence(int tag, DicomBuilder... items) {
        header(tag >>> 16, tag & 0xFFFF, "SQ", -1);
        for (DicomBuilder item : items) {
            header(0xFFFE, 0xE000, null, -1);
            out.writeBytes(item.bytes());
            header(0xFFFE, 0xE00D, null, 0);
        }
        header(0xFFFE, 0xE0DD, null, 0);
        return this;
    }

    /** Encapsulated Pixel Data: an empty offset table, then the fragments. */
    DicomBuilder encapsulated(byte[]... fragments) {
        header(0x7FE0, 0x0010, "OB", -1);
        header(0xFFFE, 0xE000, null, 0);
        for (byte[] f : fragments) {
            header(0xFFFE, 0xE000, null, f.length);
            out.writeBytes(f);
        }
        header(0xFFFE, 0xE0DD, null, 0);
        return this;
    }

    byte[] bytes() {
        return out.toByteArray();
    }

    /** A file: the preamble and DICM (when asked), the meta group naming {@code syntax}, then the data set. */
    static byte[] file(String syntax, byte[] dataSet, boolean preamble) {
        DicomBuilder meta = explicitLittle();
        meta.text(0x00020002, "UI", "1.2.840.10008.5.1.4.1.1.2");
        meta.text(0x00020010, "UI", syntax);
        ByteArrayOutputStream file = new ByteArrayOutputStream();
        if (preamble) {
            file.writeBytes(new byte[128]);
            file.writeBytes("DICM".getBytes(StandardCharsets.US_ASCII));
        }
        file.writeBytes(meta.bytes());
        file.writeBytes(syntax.equals(DEFLATED) ? deflate(dataSet) : dataSet);
        return file.toByteArray();
    }

    /** A bare deflate stream, as the Deflated syntax stores its data set. */
    private static byte[] deflate(byte[] bytes) {
        Deflater deflater = new Deflater(Deflater.DEFAULT_COMPRESSION, true);
        deflater.setInput(bytes);
        deflater.finish();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        byte[] chunk = new byte[1 << 16];
        while (!deflater.finished()) out.write(chunk, 0, deflater.deflate(chunk));
        deflater.end();
        return out.toByteArray();
    }

    /** DICOM RLE of little-endian samples: one PackBits segment per byte plane, most significant first. */
    static byte[] rle(byte[] slice, int width) {
        int samples = slice.length / width;
        java.util.List<byte[]> segments = new java.util.ArrayList<>();
        for (int s = 0; s < width; s++) {
            byte[] plane = new byte[samples];
            for (int n = 0; n < samples; n++) plane[n] = slice[n * width + width - 1 - s];
            segments.add(packBits(plane));
        }
        ByteBuffer header =
                ByteBuffer.allocate(64).order(ByteOrder.LITTLE_ENDIAN).putInt(width);
        int at = 64;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] segment : segments) {
            header.putInt(at);
            at += segment.length;
        }
        out.writeBytes(header.array());
        segments.forEach(out::writeBytes);
        if (out.size() % 2 == 1) out.write(0);
        return out.toByteArray();
    }

    /** PackBits: runs of three or more equal bytes replicated, the rest as literals. */
    private static byte[] packBits(byte[] in) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int at = 0;
        while (at < in.length) {
            int run = 1;
            while (at + run < in.length && run < 128 && in[at + run] == in[at]) run++;
            if (run >= 3) {
                out.write(1 - run);
                out.write(in[at]);
                at += run;
                continue;
            }
            int literal = 1;
            while (at + literal < in.length
                    && literal < 128
                    && !(at + literal + 2 < in.length
                            && in[at + literal] == in[at + literal + 1]
                            && in[at + literal] == in[at + literal + 2])) literal++;
            out.write(literal - 1);
            out.write(in, at, literal);
            at += literal;
        }
        return out.toByteArray();
    }

    /** A tag and length; in explicit VR with the VR too, except for items and delimiters, which have none. */
    private void header(int group, int element, String vr, int length) {
        ByteBuffer b =
                ByteBuffer.allocate(12).order(order).putShort((short) group).putShort((short) element);
        if (!explicit || vr == null) {
            b.putInt(length);
        } else if (Arrays.asList("OB", "OW", "SQ", "UN", "UT").contains(vr)) {
            b.put(vr.getBytes(StandardCharsets.US_ASCII)).putShort((short) 0).putInt(length);
        } else {
            b.put(vr.getBytes(StandardCharsets.US_ASCII)).putShort((short) length);
        }
        out.write(b.array(), 0, b.position());
    }

    /** Text padded to even length, as DICOM values are. */
    static byte[] text(String value) {
        return (value.length() % 2 == 0 ? value : value + " ").getBytes(StandardCharsets.US_ASCII);
    }
}
