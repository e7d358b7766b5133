package tiger.volume.io;

import static tiger.volume.TestVolumes.storedBytes;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.function.Consumer;
import tiger.math.Mat4;
import tiger.math.Vec3;
import tiger.volume.Volume;

/**
 * Test-only DICOM writer: one file per slice of an integer volume, in one of the three uncompressed transfer
 * syntaxes, or encoded as a {@link PixelWriter} writes it. Each file carries a sequence of undefined length before
 * the image attributes, for the reader to skip. Slices lie along a tilted normal and their files and instance numbers run opposite to their positions, so that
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

    /** Writes one slice's Pixel Data element, its samples given in the data set's byte order. */
    interface PixelWriter {
        void write(DicomBuilder data, Volume v, byte[] slice);
    }

    /** Native pixel data: the bytes as they are. */
    static final PixelWriter NATIVE =
            (data, v, slice) -> data.element(0x7FE00010, v.type().bytes() == 1 ? "OB" : "OW", slice);

    private DicomWriter() {}

    /** Writes {@code slice<n>.dcm} files; slice k of the volume goes to file {@code nz - 1 - k}. */
    static void series(Volume v, Path folder, Syntax syntax) throws IOException {
        series(v, folder, syntax.uid, syntax, true, NATIVE, data -> {});
    }

    /** Like {@link #series}, with {@code extra} elements after the image attributes. */
    static void series(Volume v, Path folder, Syntax syntax, Consumer<DicomBuilder> extra) throws IOException {
        series(v, folder, syntax.uid, syntax, true, NATIVE, extra);
    }

    /** Like {@link #series}, but declaring {@code transferSyntax} in the meta group (pixels stay uncompressed). */
    static void seriesDeclaring(Volume v, Path folder, String transferSyntax) throws IOException {
        series(v, folder, transferSyntax, Syntax.EXPLICIT_LITTLE, true, NATIVE, data -> {});
    }

    /**
     * Writes {@code v} as its affine places it (RAS+, turned to LPS): Image Orientation (Patient) from the directions
     * of the affine's i and j columns, Pixel Spacing from their lengths, slice k at the affine's {@code (0, 0, k)}
     * (the k column must lie along the slices' normal, either way). Slice k goes to file {@code slice<k>.dcm} with
     * instance number {@code k + 1}, or, {@code feetFirst}, to the opposite end of both orders.
     */
    static void placedSeries(Volume v, Path folder, boolean feetFirst) throws IOException {
        Mat4 m = v.affine().orElseThrow();
        double[] row = lps(m, 0), column = lps(m, 1);
        double across = Math.sqrt(dot(row, row)), down = Math.sqrt(dot(column, column));
        byte[] all = storedBytes(v, ByteOrder.LITTLE_ENDIAN);
        int slice = v.nx() * v.ny() * v.type().bytes();
        for (int k = 0; k < v.nz(); k++) {
            int order = feetFirst ? v.nz() - 1 - k : k;
            DicomBuilder data = new DicomBuilder(true, ByteOrder.LITTLE_ENDIAN);
            data.text(0x00080016, "UI", "1.2.840.10008.5.1.4.1.1.4");
            data.text(0x0020000E, "UI", "1.2.3.4.6");
            data.text(0x00200013, "IS", String.valueOf(order + 1));
            Vec3 position = m.transformPoint(new Vec3(0, 0, k));
            data.text(0x00200032, "DS", -position.x() + "\\" + -position.y() + "\\" + position.z());
            data.text(
                    0x00200037,
                    "DS",
                    row[0] / across + "\\" + row[1] / across + "\\" + row[2] / across + "\\" + column[0] / down + "\\"
                            + column[1] / down + "\\" + column[2] / down);
            data.us(0x00280002, 1);
            data.us(0x00280010, v.ny());
            data.us(0x00280011, v.nx());
            data.text(0x00280030, "DS", down + "\\" + across);
            data.us(0x00280100, 8 * v.type().bytes());
            data.us(0x00280101, 8 * v.type().bytes());
            data.us(0x00280103, v.type().isSigned() ? 1 : 0);
            data.text(0x00281052, "DS", String.valueOf(v.intercept()));
            data.text(0x00281053, "DS", String.valueOf(v.slope()));
            NATIVE.write(data, v, Arrays.copyOfRange(all, k * slice, (k + 1) * slice));
            Files.write(
                    folder.resolve("slice" + order + ".dcm"),
                    DicomBuilder.file(Syntax.EXPLICIT_LITTLE.uid, data.bytes(), true));
        }
    }

    /** Column {@code axis} of a RAS+ affine in LPS. */
    private static double[] lps(Mat4 m, int axis) {
        return new double[] {-m.get(0, axis), -m.get(1, axis), m.get(2, axis)};
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    /**
     * The general form: the data set encoded as {@code syntax} says, the meta group declaring {@code declared}
     * (deflated when that is the Deflated syntax), the preamble when asked, the pixel data as {@code pixels}
     * writes them, and {@code extra} elements after the image attributes (a repeated one overrides, as the reader
     * keeps the last).
     */
    static void series(
            Volume v,
            Path folder,
            String declared,
            Syntax syntax,
            boolean preamble,
            PixelWriter pixels,
            Consumer<DicomBuilder> extra)
            throws IOException {
        byte[] all = storedBytes(v, syntax.order);
        int slice = v.nx() * v.ny() * v.type().bytes();
        for (int k = 0; k < v.nz(); k++) {
            DicomBuilder data = new DicomBuilder(syntax.explicit, syntax.order);
            data.text(0x00080016, "UI", "1.2.840.10008.5.1.4.1.1.2");
            data.sequence(
                    0x00081140,
                    new DicomBuilder(syntax.explicit, syntax.order)
                            .text(0x00081150, "UI", "1.2.840.10008.5.1.4.1.1.2")
                            .text(0x00081155, "UI", "9.8.7"));
            data.text(0x00180050, "DS", String.valueOf(v.sz()));
            data.text(0x0020000E, "UI", "1.2.3.4.5");
            data.text(0x00200013, "IS", String.valueOf(v.nz() - k));
            double d = 7 + k * v.sz();
            data.text(0x00200032, "DS", "-3\\" + (-SIN * d) + "\\" + (COS * d));
            data.text(0x00200037, "DS", "1\\0\\0\\0\\" + COS + "\\" + SIN);
            data.us(0x00280002, 1);
            data.us(0x00280010, v.ny());
            data.us(0x00280011, v.nx());
            data.text(0x00280030, "DS", v.sy() + "\\" + v.sx());
            data.us(0x00280100, 8 * v.type().bytes());
            data.us(0x00280101, 8 * v.type().bytes());
            data.us(0x00280103, v.type().isSigned() ? 1 : 0);
            extra.accept(data);
            data.text(0x00281052, "DS", String.valueOf(v.intercept()));
            data.text(0x00281053, "DS", String.valueOf(v.slope()));
            pixels.write(data, v, Arrays.copyOfRange(all, k * slice, (k + 1) * slice));
            Files.write(
                    folder.resolve("slice" + (v.nz() - 1 - k) + ".dcm"),
                    DicomBuilder.file(declared, data.bytes(), preamble));
        }
    }
}
