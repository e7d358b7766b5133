package tiger.volume.io;

import java.io.BufferedInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.zip.ZipException;
import tiger.volume.VolumeException;

/** File access for readers, with I/O failures turned into VolumeExceptions that say what went wrong. */
final class VolumeFiles {
    private static final int BUFFER = 1 << 16;

    private VolumeFiles() {}

    /** The file's size in bytes. */
    static long size(Path file) throws VolumeException {
        try {
            return Files.size(file);
        } catch (IOException e) {
            throw failure(file, e);
        }
    }

    /** A buffered stream over the file from its first byte. */
    static InputStream open(Path file) throws VolumeException {
        return open(file, BUFFER);
    }

    /**
     * A stream over the file from its first byte, buffered by {@code bufferBytes}: a header parser that reads a few
     * kilobytes of a file whose voxels are read apart asks for little, and so copies no voxels twice.
     */
    static InputStream open(Path file, int bufferBytes) throws VolumeException {
        try {
            return new BufferedInputStream(Files.newInputStream(file), bufferBytes);
        } catch (IOException e) {
            throw failure(file, e);
        }
    }

    /** How the file is compressed, as its magic bytes tell. */
    static Compression compressionOf(Path file) throws VolumeException {
        try (InputStream in = Files.newInputStream(file)) {
            return Compression.sniff(in.readNBytes(2));
        } catch (IOException e) {
            throw failure(file, e);
        }
    }

    /** Up to {@code n} bytes from the start of the file, decoded when it is gzip-compressed. */
    static byte[] head(Path file, int n) throws VolumeException {
        Compression compression = compressionOf(file);
        try (InputStream in = compression.decode(open(file))) {
            return in.readNBytes(n);
        } catch (IOException e) {
            throw failure(file, e);
        }
    }

    /** The VolumeException for an I/O failure on {@code file}, its message saying what kind of failure it was. */
    static VolumeException failure(Path file, IOException e) {
        if (e instanceof NoSuchFileException) return new VolumeException(file, "file not found", e);
        if (e instanceof AccessDeniedException) return new VolumeException(file, "permission denied", e);
        if (e instanceof EOFException) return new VolumeException(file, "file ends early (truncated?)", e);
        if (e instanceof ZipException)
            return new VolumeException(file, "corrupt compressed data: " + e.getMessage(), e);
        return new VolumeException(file, "cannot read: " + e, e);
    }
}
