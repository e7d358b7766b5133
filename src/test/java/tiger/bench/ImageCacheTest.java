package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ImageCacheTest {
    @TempDir
    Path folder;

    @Test
    void makesAnImageOnceAndReadsItBackPixelForPixel() throws Exception {
        BufferedImage image = new BufferedImage(3, 2, BufferedImage.TYPE_INT_RGB);
        image.setRGB(2, 1, 0x12AB34);
        AtomicInteger made = new AtomicInteger();
        ImageCache cache = new ImageCache(folder.resolve("cache"));
        cache.get("engine-tf1-64-reference", () -> {
            made.incrementAndGet();
            return image;
        });
        // a second cache over the same folder: as the next run sees it
        BufferedImage again = new ImageCache(folder.resolve("cache")).get("engine-tf1-64-reference", () -> {
            made.incrementAndGet();
            return null;
        });
        assertEquals(1, made.get());
        assertEquals(new ImageError(0, 0), ImageError.between(image, again));
        assertTrue(Files.isRegularFile(folder.resolve("cache/engine-tf1-64-reference.png")));
    }

    @Test
    void aKeyMustBeAPlainFileName() {
        ImageCache cache = new ImageCache(folder);
        assertThrows(IllegalArgumentException.class, () -> cache.get("../escape", () -> null));
    }
}
