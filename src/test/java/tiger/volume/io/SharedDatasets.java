package tiger.volume.io;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPInputStream;

/**
 * The real datasets of {@code ../shared/datasets} (see its README for their origins and terms), and plain java.nio
 * readings of their bytes for the tests to compare the readers against.
 */
final class SharedDatasets {
    private SharedDatasets() {}

    /** The dataset's folder; the calling test is skipped, saying which folder, when it is absent. */
    static Path folder(String name) {
        Path folder = Path.of(System.getProperty("tiger.shared", "../shared"), "datasets", name);
        assumeTrue(Files.isDirectory(folder), "dataset folder " + folder.toAbsolutePath() + " is missing");
        return folder;
    }

    /** The file's bytes, gunzipped when its name ends in {@code .gz}, as a buffer of the given order. */
    static ByteBuffer bytes(Path file, ByteOrder order) throws IOException {
        byte[] bytes = Files.readAllBytes(file);
        if (file.toString().endsWith(".gz")) {
            try (InputStream in = new GZIPInputStream(Files.newInputStream(file))) {
                bytes = in.readAllBytes();
            }
        }
        return ByteBuffer.wrap(bytes).order(order);
    }

    /** The offset just after the first occurrence of {@code marker} in the file's bytes. */
    static int after(ByteBuffer bytes, String marker) {
        byte[] m = marker.getBytes(StandardCharsets.ISO_8859_1);
        outer:
        for (int at = 0; at + m.length <= bytes.limit(); at++) {
            for (int n = 0; n < m.length; n++) {
                if (bytes.get(at + n) != m[n]) continue outer;
            }
            return at + m.length;
        }
        throw new AssertionError("marker '" + marker + "' not found");
    }
}
