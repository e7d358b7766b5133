package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.util.zip.GZIPInputStream;
import java.util.zip.Inflater;
import java.util.zip.InflaterInputStream;

/** How a file's voxel bytes are encoded on disk: plain, gzip, zlib, or a bare deflate stream (DICOM's Deflated syntax). */
enum Compression {
    NONE,
    GZIP,
    ZLIB,
    DEFLATE;

    /**
     * Deflate's best case packs about 1032 bytes into one, so no deflate stream decodes to more than this many
     * times its size: the bound a header's claims are checked against before anything is allocated.
     */
    static final long MAX_DEFLATE_RATIO = 1032;

    private static final int BUFFER = 1 << 16;

    /** GZIP when {@code head} starts with the gzip magic, else NONE (zlib streams carry no reliable magic). */
    static Compression sniff(byte[] head) {
        return head.length >= 2 && (head[0] & 0xFF) == 0x1F && (head[1] & 0xFF) == 0x8B ? GZIP : NONE;
    }

    /** Wraps {@code encoded} so that reading it gives the decoded bytes; closing it closes {@code encoded}. */
    InputStream decode(InputStream encoded) throws IOException {
        switch (this) {
            case NONE:
                return encoded;
            case GZIP:
                return new GZIPInputStream(encoded, BUFFER);
            case ZLIB:
            case DEFLATE:
                Inflater inflater = new Inflater(this == DEFLATE);
                return new InflaterInputStream(encoded, inflater, BUFFER) {
                    @Override
                    public void close() throws IOException {
                        try {
                            super.close();
                        } finally {
                            inflater.end();
                        }
                    }
                };
            default:
                throw new AssertionError(this);
        }
    }

    /** The most bytes {@code encodedBytes} can decode to. */
    long maxDecoded(long encodedBytes) {
        if (this == NONE) return encodedBytes;
        return encodedBytes > Long.MAX_VALUE / MAX_DEFLATE_RATIO ? Long.MAX_VALUE : encodedBytes * MAX_DEFLATE_RATIO;
    }
}
