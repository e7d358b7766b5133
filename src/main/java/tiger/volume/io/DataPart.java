package tiger.volume.io;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import tiger.volume.VolumeException;

/**
 * One file's share of a volume's voxels: they start {@code offset} bytes into the file (after a header), are
 * encoded with {@code compression}, and once decoded follow {@code skip} further bytes.
 */
record DataPart(Path file, long offset, Compression compression, long skip) {
    /** The whole of {@code file}, its compression told by its magic bytes. */
    static DataPart sniffed(Path file) throws VolumeException {
        return new DataPart(file, 0, VolumeFiles.compressionOf(file), 0);
    }

    /** The most voxel bytes the file can deliver, from its size on disk. */
    long maxVoxelBytes() throws VolumeException {
        long encoded = Math.max(0, VolumeFiles.size(file) - offset);
        return Math.max(0, compression.maxDecoded(encoded) - skip);
    }

    /** Opens the file, decoded and positioned at its first voxel byte. */
    InputStream open() throws VolumeException {
        InputStream in = VolumeFiles.open(file);
        try {
            in.skipNBytes(offset);
            InputStream decoded = compression.decode(in);
            decoded.skipNBytes(skip);
            return decoded;
        } catch (EOFException e) {
            close(in);
            throw new VolumeException(
                    file,
                    "file ends before its voxel data, which should start at byte "
                            + (compression == Compression.NONE ? offset + skip : offset),
                    e);
        } catch (IOException e) {
            close(in);
            throw VolumeFiles.failure(file, e);
        }
    }

    private static void close(InputStream in) {
        try {
            in.close();
        } catch (IOException ignored) {
            // the read has already failed; that failure is the one to report
        }
    }
}
