package tiger.volume.io;

import java.nio.file.Files;
import java.nio.file.Path;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.zarr.LocalStore;
import tiger.volume.zarr.OmeZarr;

/** A folder holding an OME-Zarr image or a Zarr v2 array: one level of it, read whole ({@link ReadOptions#level()}). */
final class OmeZarrReader implements VolumeReader {
    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return Files.isDirectory(path) && (Files.isRegularFile(path.resolve(".zattrs")) || Files.isRegularFile(path.resolve(".zarray")));
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        return OmeZarr.open(new LocalStore(path)).readVolume(options.level());
    }
}
