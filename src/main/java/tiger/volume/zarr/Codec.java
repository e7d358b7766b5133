package tiger.volume.zarr;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.util.zip.DataFormatException;
import java.util.zip.Deflater;
import java.util.zip.GZIPInputStream;
import java.util.zip.Inflater;

/**
 * How a chunk's bytes are stored: the Zarr v2 compressors Tiger decodes. Decoding produces exactly the chunk's size
 * or fails, so a chunk that decodes short or long (a zip bomb included) never yields wrong voxels or more memory.
 */
public enum Codec {
    /** {@code "compressor": null}. */
    NONE,
    /** numcodecs {@code zlib}. */
    ZLIB,
    /** numcodecs {@code gzip}. */
    GZIP;

    /**
     * The most bytes a stored chunk of {@code decodedBytes} may take: deflate adds at most 5 bytes per 16 KiB block
     * and a few of framing to incompressible data; a margin above that bounds a remote body.
     * @param decodedBytes the chunk's decoded size
     * @return the bound
     */
    public int maxStoredBytes(int decodedBytes) {
        long bound = this == NONE ? decodedBytes : decodedBytes + decodedBytes / 1024L + 1024;
        return (int) Math.min(Integer.MAX_VALUE - 8, bound);
    }

    /**
     * Decodes a stored chunk.
     * @param stored the stored bytes
     * @param decodedBytes the size the chunk must decode to
     * @return the decoded bytes, exactly {@code decodedBytes}
     * @throws IOException saying how the chunk is wrong (short, long, corrupt)
     */
    byte[] decode(byte[] stored, int decodedBytes) throws IOException {
        switch (this) {
            case NONE:
                if (stored.length != decodedBytes) {
                    throw new IOException("holds " + stored.length + " bytes, the chunk needs " + decodedBytes);
                }
                return stored;
            case ZLIB:
                return inflate(stored, decodedBytes);
            case GZIP:
                try (InputStream in = new GZIPInputStream(new ByteArrayInputStream(stored))) {
                    byte[] out = new byte[decodedBytes];
                    int n = in.readNBytes(out, 0, decodedBytes);
                    if (n < decodedBytes)
                        throw new IOException("decodes to " + n + " bytes, the chunk needs " + decodedBytes);
                    if (in.read() >= 0)
                        throw new IOException("decodes to more than the chunk's " + decodedBytes + " bytes");
                    return out;
                }
            default:
                throw new AssertionError(this);
        }
    }

    private static byte[] inflate(byte[] stored, int decodedBytes) throws IOException {
        Inflater inflater = new Inflater();
        try {
            inflater.setInput(stored);
            byte[] out = new byte[decodedBytes];
            int n = 0;
            while (n < decodedBytes && !inflater.finished()) {
                int got = inflater.inflate(out, n, decodedBytes - n);
                if (got == 0 && (inflater.needsInput() || inflater.needsDictionary())) break;
                n += got;
            }
            if (n < decodedBytes) throw new IOException("decodes to " + n + " bytes, the chunk needs " + decodedBytes);
            if (!inflater.finished() && inflater.inflate(new byte[1]) > 0) {
                throw new IOException("decodes to more than the chunk's " + decodedBytes + " bytes");
            }
            return out;
        } catch (DataFormatException e) {
            throw new IOException("corrupt zlib data: " + e.getMessage(), e);
        } finally {
            inflater.end();
        }
    }

    /** {@return {@code raw} compressed as a zlib stream, the codec Tiger writes} */
    static byte[] zlib(byte[] raw) {
        Deflater deflater = new Deflater(Deflater.DEFAULT_COMPRESSION);
        try {
            deflater.setInput(raw);
            deflater.finish();
            ByteArrayOutputStream out = new ByteArrayOutputStream(raw.length / 4 + 64);
            byte[] buffer = new byte[1 << 16];
            while (!deflater.finished()) out.write(buffer, 0, deflater.deflate(buffer));
            return out.toByteArray();
        } finally {
            deflater.end();
        }
    }
}
