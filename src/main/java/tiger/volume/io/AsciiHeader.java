package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import tiger.volume.VolumeException;

/**
 * Reads the text at the start of a file one byte at a time, so that the stream is left at the first byte after
 * it, where attached binary data begins. Bounded: a NUL byte, a line over 64 KiB or a header over 16 MiB ends the
 * read with an error instead of a long scan through binary data.
 */
final class AsciiHeader {
    private static final int MAX_LINE = 1 << 16;
    private static final long MAX_HEADER = 1 << 24;

    private final Path file;
    private final InputStream in;
    private long bytesRead;

    /** @param in the file's stream from its first byte; buffered, since it is read byte by byte */
    AsciiHeader(Path file, InputStream in) {
        this.file = file;
        this.in = in;
    }

    /** Bytes consumed so far: the offset of whatever follows the header. */
    long bytesRead() {
        return bytesRead;
    }

    /** The next line without its line end ({@code \n} or {@code \r\n}), or null at the end of the file. */
    String readLine() throws VolumeException {
        StringBuilder line = new StringBuilder();
        int c;
        while ((c = nextByte()) != '\n') {
            if (c < 0) return line.length() == 0 ? null : line.toString();
            append(line, c);
        }
        int end = line.length();
        if (end > 0 && line.charAt(end - 1) == '\r') line.setLength(end - 1);
        return line.toString();
    }

    /** The text up to the next {@code end} character, which is consumed but not returned. */
    String readThrough(char end) throws VolumeException {
        StringBuilder text = new StringBuilder();
        int c;
        while ((c = nextByte()) != end) {
            if (c < 0) throw new VolumeException(file, "header ends before the expected '" + end + "'");
            append(text, c);
        }
        return text.toString();
    }

    /** Whether the text that comes next starts with {@code prefix}; consumes nothing. */
    boolean nextStartsWith(String prefix) throws VolumeException {
        try {
            in.mark(prefix.length());
            byte[] next = in.readNBytes(prefix.length());
            in.reset();
            return new String(next, StandardCharsets.ISO_8859_1).equals(prefix);
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }

    /** Skips {@code n} bytes of binary data inside the header (an array before the one wanted). */
    void skip(long n) throws VolumeException {
        try {
            in.skipNBytes(n);
            bytesRead += n;
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }

    private void append(StringBuilder text, int c) throws VolumeException {
        if (c == 0) throw new VolumeException(file, "binary data inside the header at byte " + (bytesRead - 1));
        if (text.length() == MAX_LINE) {
            throw new VolumeException(file, "header line over " + MAX_LINE + " characters at byte " + bytesRead);
        }
        text.append((char) c);
    }

    private int nextByte() throws VolumeException {
        if (bytesRead == MAX_HEADER) throw new VolumeException(file, "header is longer than " + MAX_HEADER + " bytes");
        try {
            int c = in.read();
            if (c >= 0) bytesRead++;
            return c;
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }
}
