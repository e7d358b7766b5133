package tiger.volume.io;

import java.nio.file.Path;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * One volume format. {@link Volumes} asks each reader in turn whether it takes a path and lets the first that does
 * read it, so a new format is one new implementation added to that list.
 */
interface VolumeReader {
    /**
     * Whether this reader takes {@code path}: by the magic bytes in {@code head}, by the path's name, or by what the
     * options ask for.
     * @param head the file's first bytes, decoded when it is gzip-compressed; empty for a folder, a pattern or a
     *             file that cannot be read
     */
    boolean canRead(Path path, byte[] head, ReadOptions options);

    /** Whether the format can hold several time points, one of which {@link ReadOptions#frame} picks. */
    default boolean readsTimePoints() {
        return false;
    }

    /** Whether a path can hold several series, one of which {@link ReadOptions#series} picks. */
    default boolean readsSeries() {
        return false;
    }

    /** Reads the volume; every problem with the input is a VolumeException naming the file and what is wrong. */
    Volume read(Path path, ReadOptions options) throws VolumeException;
}
