package tiger.volume.io;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.util.Base64;

/**
 * The base64 characters of a VTK XML element's content or appended section, without white space, ending at the
 * next {@code <}. VTK encodes an array's header and its data as separate base64 units, each padded on its own, so
 * the header is decoded unit by unit ({@link #decodeUnit}) and the data through {@link #decodedRest}.
 */
final class Base64Text extends InputStream {
    private final InputStream in;
    private boolean ended;

    Base64Text(InputStream in) {
        this.in = in;
    }

    /** Decodes the next base64 unit, which encodes exactly {@code bytes} bytes. */
    byte[] decodeUnit(int bytes) throws IOException {
        int chars = (bytes + 2) / 3 * 4;
        byte[] text = readNBytes(chars);
        if (text.length < chars) throw new EOFException("base64 text ends inside a header");
        byte[] decoded;
        try {
            decoded = Base64.getDecoder().decode(text);
        } catch (IllegalArgumentException e) {
            throw new IOException("invalid base64 text: " + e.getMessage(), e);
        }
        if (decoded.length < bytes) {
            throw new IOException("base64 header unit decodes to " + decoded.length + " bytes, not " + bytes);
        }
        return decoded;
    }

    /** The decoded bytes of everything that follows. */
    InputStream decodedRest() {
        return Base64.getDecoder().wrap(this);
    }

    @Override
    public int read() throws IOException {
        byte[] one = new byte[1];
        return read(one, 0, 1) < 0 ? -1 : one[0] & 0xFF;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        if (len == 0) return 0;
        while (!ended) {
            int n = in.read(b, off, len);
            if (n < 0) {
                ended = true;
                break;
            }
            int kept = 0;
            for (int at = off; at < off + n; at++) {
                byte c = b[at];
                if (c == '<') {
                    ended = true;
                    break;
                }
                if (c != ' ' && c != '\n' && c != '\r' && c != '\t') b[off + kept++] = c;
            }
            if (kept > 0) return kept;
        }
        return -1;
    }

    @Override
    public void close() throws IOException {
        in.close();
    }
}
