package tiger.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import tiger.volume.VolumeException;

/** The folder store resolves no key outside its folder and reads no value past the bound it is given. */
class LocalStoreTest {
    @TempDir
    Path tmp;

    @ParameterizedTest
    @ValueSource(
            strings = {"../secret", "a/../../secret", "/etc/passwd", "a//b", "a\\..\\b", "./a", "a/.", "C:x", "%2e%2e/x"
            })
    void keysThatCouldLeaveTheStoreAreRefused(String key) throws Exception {
        Path store = Files.createDirectories(tmp.resolve("store"));
        Files.writeString(tmp.resolve("secret"), "s");
        VolumeException e = assertThrows(VolumeException.class, () -> new LocalStore(store).read(key, 100));
        assertTrue(e.getMessage().contains("key '" + key + "' refused"), e.getMessage());
    }

    @Test
    void aSymbolicLinkOutOfTheStoreIsRefusedOneInsideIsRead() throws Exception {
        Path store = Files.createDirectories(tmp.resolve("store"));
        Files.writeString(tmp.resolve("secret"), "outside");
        Files.writeString(store.resolve("inside"), "inside");
        Files.createSymbolicLink(store.resolve("out"), tmp.resolve("secret"));
        Files.createSymbolicLink(store.resolve("in"), store.resolve("inside"));
        LocalStore s = new LocalStore(store);
        VolumeException e = assertThrows(VolumeException.class, () -> s.read("out", 100));
        assertTrue(e.getMessage().contains("outside the store"), e.getMessage());
        assertArrayEquals("inside".getBytes(), s.read("in", 100).orElseThrow());
    }

    @Test
    void aMissingKeyIsEmptyAndALongValueIsRefused() throws Exception {
        Path store = Files.createDirectories(tmp.resolve("store"));
        Files.write(store.resolve("big"), new byte[101]);
        LocalStore s = new LocalStore(store);
        assertTrue(s.read("nothing/here", 100).equals(Optional.empty()));
        VolumeException e = assertThrows(VolumeException.class, () -> s.read("big", 100));
        assertTrue(e.getMessage().contains("holds more than the 100 bytes its metadata allows"), e.getMessage());
        assertArrayEquals(new byte[101], s.read("big", 101).orElseThrow());
    }
}
