package tiger.volume.io;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import tiger.volume.VolumeException;

/**
 * DICOM RLE Lossless (PS3.5 annex G): one frame is a 64-byte header of up to 15 segment offsets, then the segments,
 * each one byte plane of the samples (most significant first) packed with PackBits. Decodes a frame into the
 * little-endian samples a volume holds.
 */
final class RleDecoder {
    private static final int HEADER_BYTES = 64;

    private RleDecoder() {}

    /**
     * The {@code samples} samples of {@code bytesPerSample} bytes that {@code frame} encodes, little-endian.
     * @throws VolumeException naming {@code file} when the frame is malformed or decodes to too few bytes
     */
    static byte[] decode(Path file, byte[] frame, int samples, int bytesPerSample) throws VolumeException {
        if (frame.length < HEADER_BYTES)
            throw new VolumeException(file, "RLE frame of " + frame.length + " bytes has no header");
        ByteBuffer header = ByteBuffer.wrap(frame, 0, HEADER_BYTES).order(ByteOrder.LITTLE_ENDIAN);
        long segments = header.getInt(0) & 0xFFFFFFFFL;
        if (segments != bytesPerSample) {
            throw new VolumeException(
                    file,
                    "RLE frame has " + segments + " segments where " + bytesPerSample + "-byte greyscale samples need "
                            + bytesPerSample);
        }
        byte[] out = new byte[Math.multiplyExact(samples, bytesPerSample)];
        for (int s = 0; s < segments; s++) {
            long start = header.getInt(4 + 4 * s) & 0xFFFFFFFFL;
            long end = s + 1 < segments ? header.getInt(8 + 4 * s) & 0xFFFFFFFFL : frame.length;
            if (start < HEADER_BYTES || end < start || end > frame.length) {
                throw new VolumeException(
                        file,
                        "RLE segment " + s + " lies at bytes " + start + ".." + end + " of a " + frame.length
                                + "-byte frame");
            }
            // segment 0 holds the most significant bytes, which come last in a little-endian sample
            int got = unpack(frame, (int) start, (int) end, out, bytesPerSample - 1 - s, bytesPerSample, samples);
            if (got < samples) {
                throw new VolumeException(
                        file, "RLE segment " + s + " decodes to " + got + " of its " + samples + " bytes");
            }
        }
        return out;
    }

    /**
     * PackBits from {@code in[from..to)} into every {@code stride}-th byte of {@code out} from {@code first} on, up
     * to {@code count} bytes (a run beyond them is cut, as padding may be); returns the bytes decoded.
     */
    private static int unpack(byte[] in, int from, int to, byte[] out, int first, int stride, int count) {
        int at = from, n = 0;
        while (at < to && n < count) {
            int header = in[at++];
            if (header >= 0) {
                int run = Math.min(header + 1, Math.min(to - at, count - n));
                for (int r = 0; r < run; r++) out[first + stride * n++] = in[at++];
                if (run < header + 1) break;
            } else if (header != -128) {
                if (at >= to) break;
                byte value = in[at++];
                int run = Math.min(1 - header, count - n);
                for (int r = 0; r < run; r++) out[first + stride * n++] = value;
            }
        }
        return n;
    }
}
