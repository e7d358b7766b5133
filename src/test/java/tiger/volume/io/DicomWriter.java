package tiger.volume.io;

import static tiger.volume.TestVolumes.storedBytes;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * Test-only DICOM writer: one file per slice of an 8- or 16-bit volume, in one of the three uncompressed transfer
 * syntaxes. Each file carries a sequence of undefined length before the image attributes, for the reader to skip.
 * Slices lie along a tilted normal and their files and instance numbers run opposite to their positions, so that
 * only the positions projected on the normal give the right order.
 */
final class DicomWriter {
    enum Syntax {
        IMPLICIT_LITTLE("1.2.840.10008.1.2", false, ByteOrder.LITTLE_ENDIAN),
        EXPLICIT_LITTLE("1.2.840.10008.1.2.1", true, ByteOrder.LITTLE_ENDIAN),
        EXPLICIT_BIG("1.2.840.10008.1.2.2", true, ByteOrder.BIG_ENDIAN);

        final String uid;
        final boolean explicit;
        final ByteOrder order;

        Syntax(String uid, boolean explicit, ByteOrder order) {
            this.uid = uid;
            this.explicit = explicit;
            this.order = order;
        }
    }

    /** Orientation: rows along x, columns tilted 30 degrees from y towards z. */
    static final double COS = Math.cos(Math.toRadians(30)), SIN = Math.sin(Math.toRadians(30));

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final boolean explicit;
    private final ByteOrder order;

    private DicomWriter(boolean explicit, ByteOrder order) {
        this.explicit = explicit;
        this.order = order;
    }

    /** Writes {@code slice<n>.dcm} files; slice k of the volume goes to file {@code nz - 1 - k}. */
    static void series(Volume v, Path folder, Syntax syntax) throws IOException {
        writeSeries(v, folder, syntax.uid, syntax);
    }

    /** Like {@link #series}, but declaring {@code transferSyntax} in the meta group (pixels stay uncompressed). */
    static void seriesDeclaring(Volume v, Path folder, String transferSyntax) throws IOException {
        writeSeries(v, folder, transferSyntax, Syntax.EXPLICIT_LITTLE);
    }

    private static void writeSeries(Volume v, Path folder, String declared, Syntax syntax) throws IOException {
        byte[] all = storedBytes(v, syntax.order);
        int slice = v.nx() * v.ny() * v.type().bytes();
        for (int k = 0; k < v.nz(); k++) {
            DicomWriter meta = new DicomWriter(true, ByteOrder.LITTLE_ENDIAN);
            meta.element(0x0002, 0x0002, "UI", text("1.2.840.10008.5.1.4.1.1.2"));
            meta.element(0x0002, 0x0010, "UI", text(declared));
            DicomWriter data = new DicomWriter(syntax.explicit, syntax.order);
            data.element(0x0008, 0x0016, "UI", text("1.2.840.10008.5.1.4.1.1.2"));
            data.undefinedLengthSequence(0x0008, 0x1140);
            data.element(0x0018, 0x0050, "DS", text(String.valueOf(v.sz())));
            data.element(0x0020, 0x000E, "UI", text("1.2.3.4.5"));
            data.element(0x0020, 0x0013, "IS", text(String.valueOf(v.nz() - k)));
            double d = 7 + k * v.sz();
            data.element(0x0020, 0x0032, "DS", text("-3\\" + (-SIN * d) + "\\" + (COS * d)));
            data.element(0x0020, 0x0037, "DS", text("1\\0\\0\\0\\" + COS + "\\" + SIN));
            data.element(0x0028, 0x0002, "US", data.u16(1));
            data.element(0x0028, 0x0010, "US", data.u16(v.ny()));
            data.element(0x0028, 0x0011, "US", data.u16(v.nx()));
            data.element(0x0028, 0x0030, "DS", text(v.sy() + "\\" + v.sx()));
            data.element(0x0028, 0x0100, "US", data.u16(8 * v.type().bytes()));
            data.element(0x0028, 0x0101, "US", data.u16(8 * v.type().bytes()));
            data.element(0x0028, 0x0103, "US", data.u16(v.type().isSigned() ? 1 : 0));
            data.element(0x0028, 0x1052, "DS", text(String.valueOf(v.intercept())));
            data.element(0x0028, 0x1053, "DS", text(String.valueOf(v.slope())));
            data.element(0x7FE0, 0x0010, v.type().bytes() == 1 ? "OB" : "OW", Arrays.copyOfRange(all, k * slice, (k
                    + 1) * slice));
            ByteArrayOutputStream file = new ByteArrayOutputStream();
            file.write(new byte[128]);
            file.write("DICM".getBytes(StandardCharsets.US_ASCII));
            meta.out.writeTo(file);
            data.out.writeTo(file);
            Files.write(folder.resolve("slice" + (v.nz() - 1 - k) + ".dcm"), file.toByteArray());
        }
    }

    /** A sequence of undefined length holding one item of undefined length with two attributes. */
    private void undefinedLengthSequence(int group, int element) {
        header(group, element, "SQ", -1);
        header(0xFFFE, 0xE000, null, -1);
        element(0x0008, 0x1150, "UI", text("1.2.840.10008.5.1.4.1.1.2"));
        element(0x0008, 0x1155, "UI", text("9.8.7"));
        header(0xFFFE, 0xE00D, null, 0);
        header(0xFFFE, 0xE0DD, null, 0);
    }

    private void element(int group, int element, String vr, byte[] value) {
        header(group, element, vr, value.length);
        out.writeBytes(value);
    }

    /** A tag and length; in explicit VR with the VR too, except for items and delimiters, which have none. */
    private void header(int group, int element, String vr, int length) {
        ByteBuffer b = ByteBuffer.allocate(12).order(order).putShort((short) group).putShort((short) element);
        if (!explicit || vr == null) {
            b.putInt(length);
        } else if (Arrays.asList("OB", "OW", "SQ", "UN", "UT").contains(vr)) {
            b.put(vr.getBytes(StandardCharsets.US_ASCII)).putShort((short) 0).putInt(length);
        } else {
            b.put(vr.getBytes(StandardCharsets.US_ASCII)).putShort((short) length);
        }
        out.write(b.array(), 0, b.position());
    }

    private byte[] u16(int value) { return ByteBuffer.allocate(2).order(order).putShort((short) value).array(); }

    /** Text padded to even length, as DICOM values are. */
    private static byte[] text(String value) {
        return (value.length() % 2 == 0 ? value : value + " ").getBytes(StandardCharsets.US_ASCII);
    }
}
