package tiger.volume.zarr;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Optional;
import tiger.volume.VolumeException;

/**
 * A store in a local folder, one file per key. No key resolves outside the folder: keys are checked
 * ({@link StoreKey}), and a file reached through a symbolic link must lie inside the folder's real path.
 */
public final class LocalStore implements ZarrStore {
    private final Path root;

    /**
     * A store over {@code folder}.
     * @param folder an existing folder
     * @throws VolumeException when it is no readable folder
     */
    public LocalStore(Path folder) throws VolumeException {
        if (!Files.isDirectory(folder)) throw new VolumeException(folder, "not a folder (a Zarr store is one)");
        try {
            this.root = folder.toRealPath();
        } catch (IOException e) {
            throw new VolumeException(folder, "cannot open the store: " + e, e);
        }
    }

    /**
     * {@return whether {@code path} is a folder holding a Zarr v2 store: an OME-Zarr image ({@code .zattrs}) or an
     * array ({@code .zarray}) at its root}
     * @param path a file or folder
     */
    public static boolean holdsZarr(Path path) {
        return Files.isDirectory(path)
                && (Files.isRegularFile(path.resolve(".zattrs")) || Files.isRegularFile(path.resolve(".zarray")));
    }

    @Override
    public String location() {
        return root.toString();
    }

    @Override
    public Optional<byte[]> read(String key, int maxBytes) throws VolumeException {
        StoreKey.check(location(), key);
        Path file = root.resolve(key);
        Path real;
        try {
            real = file.toRealPath();
        } catch (NoSuchFileException e) {
            return Optional.empty();
        } catch (IOException e) {
            throw new VolumeException(file, "cannot read: " + e, e);
        }
        if (!real.startsWith(root)) {
            throw new VolumeException(file, "resolves to " + real + ", outside the store " + root + "; refused");
        }
        if (!Files.isRegularFile(real)) throw new VolumeException(file, "not a file");
        try (InputStream in = Files.newInputStream(real)) {
            byte[] value = in.readNBytes(maxBytes);
            if (in.read() >= 0) {
                throw new VolumeException(file, "holds more than the " + maxBytes + " bytes its metadata allows");
            }
            return Optional.of(value);
        } catch (IOException e) {
            throw new VolumeException(file, "cannot read: " + e, e);
        }
    }
}
