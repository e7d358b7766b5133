package tiger.bench;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.concurrent.Callable;
import javax.imageio.ImageIO;

/**
 * PNG images that are expensive to make (references at step 1/16 voxel) kept in a folder between runs, one file
 * per key. The key must name everything the image depends on; deleting the folder recomputes them all.
 */
final class ImageCache {
    private final Path folder;

    ImageCache(Path folder) {
        this.folder = folder;
    }

    /** The image stored under {@code key}, or the one {@code make} returns, stored there first. */
    BufferedImage get(String key, Callable<BufferedImage> make) throws Exception {
        if (!key.matches("[A-Za-z0-9._-]+")) throw new IllegalArgumentException("not a file name: '" + key + "'");
        Path file = folder.resolve(key + ".png");
        if (Files.isRegularFile(file)) {
            BufferedImage cached = ImageIO.read(file.toFile());
            if (cached != null) return cached;
        }
        BufferedImage image = make.call();
        Files.createDirectories(folder);
        Path partial = folder.resolve(key + ".png.part");
        if (!ImageIO.write(image, "png", partial.toFile())) throw new IOException("no PNG writer for " + file);
        Files.move(partial, file, StandardCopyOption.REPLACE_EXISTING);
        return image;
    }
}
