package tiger.volume.io;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import tiger.math.Mat4;
import tiger.volume.VolumeException;

/**
 * The fields of a NIfTI-1, NIfTI-2 or Analyze 7.5 header that a volume needs, whichever of the three layouts held
 * them: NIfTI-1 and Analyze share the 348-byte layout of 16-bit dims and float fields (Analyze has no magic, and
 * SPM's Analyze keeps a scale factor in {@code funused1}, where NIfTI-1 has {@code scl_slope}); NIfTI-2 is 540
 * bytes of 64-bit dims and double fields. The byte order is the one in which {@code sizeof_hdr} reads right.
 * @param dims    dim[0..7]: the rank, then each axis' size
 * @param pixdim  pixdim[0..7]: pixdim[1..3] are the voxel spacing
 * @param affine  index to RAS+ millimetres: the sform when sform_code > 0, else the qform when qform_code > 0, else
 *                null (Analyze has neither)
 */
record NiftiHeader(
        Kind kind,
        ByteOrder order,
        long[] dims,
        int datatype,
        int bitpix,
        double[] pixdim,
        double voxOffset,
        double slope,
        double intercept,
        Mat4 affine) {
    /** The three layouts, and whether the voxels follow the header in the same file. */
    enum Kind {
        NIFTI1_SINGLE("NIfTI-1", true),
        NIFTI1_PAIR("NIfTI-1", false),
        NIFTI2_SINGLE("NIfTI-2", true),
        NIFTI2_PAIR("NIfTI-2", false),
        ANALYZE("Analyze 7.5", false);

        final String label;
        final boolean singleFile;

        Kind(String label, boolean singleFile) {
            this.label = label;
            this.singleFile = singleFile;
        }
    }

    static final int NIFTI1_BYTES = 348, NIFTI2_BYTES = 540;

    /** Whether {@code head} starts like one of the three headers (sizeof_hdr 348 or 540, in either order). */
    static boolean looksLike(byte[] head) {
        if (head.length < 4) return false;
        for (ByteOrder order : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
            int size = ByteBuffer.wrap(head, 0, 4).order(order).getInt();
            if (size == NIFTI1_BYTES || size == NIFTI2_BYTES) return true;
        }
        return false;
    }

    /** Whether {@code head} holds a NIfTI magic where NIfTI-1 or NIfTI-2 keeps it. */
    static boolean hasMagic(byte[] head) {
        String one = head.length >= NIFTI1_BYTES ? new String(head, 344, 4, StandardCharsets.ISO_8859_1) : "";
        String two = head.length >= 8 ? new String(head, 4, 4, StandardCharsets.ISO_8859_1) : "";
        return one.equals("n+1\0") || one.equals("ni1\0") || two.equals("n+2\0") || two.equals("ni2\0");
    }

    /** The header in {@code bytes} (at least its first 540, or all of a shorter file). */
    static NiftiHeader parse(Path path, byte[] bytes) throws VolumeException {
        if (bytes.length < NIFTI1_BYTES) throw new VolumeException(path, "is shorter than the 348-byte NIfTI-1 header");
        ByteBuffer h = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
        if (h.getInt(0) != NIFTI1_BYTES && h.getInt(0) != NIFTI2_BYTES) h.order(ByteOrder.BIG_ENDIAN);
        int size = h.getInt(0);
        if (size == NIFTI2_BYTES) return nifti2(path, h, bytes);
        if (size != NIFTI1_BYTES) {
            throw new VolumeException(
                    path,
                    "sizeof_hdr is " + h.order(ByteOrder.LITTLE_ENDIAN).getInt(0)
                            + ", neither 348 (NIfTI-1, Analyze 7.5) nor 540 (NIfTI-2)");
        }
        String magic = new String(bytes, 344, 4, StandardCharsets.ISO_8859_1);
        Kind kind =
                magic.equals("n+1\0") ? Kind.NIFTI1_SINGLE : magic.equals("ni1\0") ? Kind.NIFTI1_PAIR : Kind.ANALYZE;
        long[] dims = new long[8];
        double[] pixdim = new double[8];
        for (int d = 0; d < 8; d++) {
            dims[d] = h.getShort(40 + 2 * d);
            pixdim[d] = h.getFloat(76 + 4 * d);
        }
        double slope = h.getFloat(112), intercept = kind == Kind.ANALYZE ? 0 : h.getFloat(116);
        Mat4 affine = null;
        if (kind != Kind.ANALYZE) {
            double[] q = new double[6], s = new double[12];
            for (int n = 0; n < 6; n++) q[n] = h.getFloat(256 + 4 * n);
            for (int n = 0; n < 12; n++) s[n] = h.getFloat(280 + 4 * n);
            affine = affine(h.getShort(252), h.getShort(254), q, s, pixdim);
        }
        return new NiftiHeader(
                kind,
                h.order(),
                dims,
                h.getShort(70),
                h.getShort(72),
                pixdim,
                h.getFloat(108),
                slope,
                intercept,
                affine);
    }

    private static NiftiHeader nifti2(Path path, ByteBuffer h, byte[] bytes) throws VolumeException {
        if (bytes.length < NIFTI2_BYTES) throw new VolumeException(path, "is shorter than the 540-byte NIfTI-2 header");
        String magic = new String(bytes, 4, 4, StandardCharsets.ISO_8859_1);
        Kind kind = magic.equals("n+2\0") ? Kind.NIFTI2_SINGLE : magic.equals("ni2\0") ? Kind.NIFTI2_PAIR : null;
        if (kind == null) {
            throw new VolumeException(
                    path, "sizeof_hdr says NIfTI-2 but its magic is '" + magic.trim() + "', neither n+2 nor ni2");
        }
        long[] dims = new long[8];
        double[] pixdim = new double[8];
        for (int d = 0; d < 8; d++) {
            dims[d] = h.getLong(16 + 8 * d);
            pixdim[d] = h.getDouble(104 + 8 * d);
        }
        double[] q = new double[6], s = new double[12];
        for (int n = 0; n < 6; n++) q[n] = h.getDouble(352 + 8 * n);
        for (int n = 0; n < 12; n++) s[n] = h.getDouble(400 + 8 * n);
        return new NiftiHeader(
                kind,
                h.order(),
                dims,
                h.getShort(12),
                h.getShort(14),
                pixdim,
                h.getLong(168),
                h.getDouble(176),
                h.getDouble(184),
                affine(h.getInt(344), h.getInt(348), q, s, pixdim));
    }

    /**
     * The sform rows {@code s} (x, y, z rows of 4) when {@code sformCode > 0}, else the qform of quaternion
     * {@code q[0..2]} (b, c, d) and offset {@code q[3..5]} scaled by pixdim[1..3] and qfac = pixdim[0] (−1 flips k,
     * anything else is +1), as the NIfTI-1 standard's method 2 and 3 say; null when neither code is set or a
     * value is not finite.
     */
    private static Mat4 affine(int qformCode, int sformCode, double[] q, double[] s, double[] pixdim) {
        double[] rows;
        if (sformCode > 0) {
            rows = new double[] {s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8], s[9], s[10], s[11], 0, 0, 0, 1};
        } else if (qformCode > 0) {
            double b = q[0], c = q[1], d = q[2], a = Math.sqrt(Math.max(0, 1 - (b * b + c * c + d * d)));
            double qfac = pixdim[0] == -1 ? -1 : 1, dx = pixdim[1], dy = pixdim[2], dz = qfac * pixdim[3];
            rows = new double[] {
                (a * a + b * b - c * c - d * d) * dx,
                2 * (b * c - a * d) * dy,
                2 * (b * d + a * c) * dz,
                q[3],
                2 * (b * c + a * d) * dx,
                (a * a + c * c - b * b - d * d) * dy,
                2 * (c * d - a * b) * dz,
                q[4],
                2 * (b * d - a * c) * dx,
                2 * (c * d + a * b) * dy,
                (a * a + d * d - b * b - c * c) * dz,
                q[5],
                0,
                0,
                0,
                1
            };
        } else {
            return null;
        }
        for (double x : rows) if (!Double.isFinite(x)) return null;
        return Mat4.ofRows(rows);
    }
}
