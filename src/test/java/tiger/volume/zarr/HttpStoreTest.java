package tiger.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * The HTTP store against a hostile server on 127.0.0.1 that serves an OME-Zarr pyramid written by
 * {@link OmeZarrWriter}, some keys answered wrongly on purpose. Each test is bounded by a JUnit timeout, so a hang
 * fails it. The store's limits here: 2 s to connect, 1 s per response, 3 attempts, 10 ms back-off.
 */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class HttpStoreTest {
    private static final HttpStore.Limits LIMITS =
            new HttpStore.Limits(Duration.ofSeconds(2), Duration.ofSeconds(1), 3, Duration.ofMillis(10));
    /** Float32 voxels, zero in the first 64³ chunk, which is therefore left out and must read as the fill value. */
    private static final Volume VOLUME =
            SyntheticVolumes.generate(80, 72, 70, (i, j, k) -> i < 64 && j < 64 && k < 64 ? 0 : i + 2 * j + 3 * k);

    private static final int CHUNK_BYTES = 64 * 64 * 64 * 4;
    private static final String CHUNK = "0/0.0.0";

    @TempDir
    Path dir;

    private Path folder;
    private HostileServer server;

    @BeforeEach
    void serve() {
        folder = dir.resolve("image.ome.zarr");
        OmeZarrWriter.write(VOLUME, folder);
        server = new HostileServer(folder);
    }

    @AfterEach
    void stop() {
        server.close();
    }

    private ZarrArray level0() {
        return OmeZarr.open(new HttpStore(server.base(), LIMITS)).level(0).array();
    }

    @Test
    void thePyramidReadsOverHttpAsFromTheFolderMissingChunksIncluded() throws Exception {
        OmeZarr remote = OmeZarr.open(new HttpStore(server.base(), LIMITS)),
                local = OmeZarr.open(new LocalStore(folder));
        assertEquals(local.levelCount(), remote.levelCount());
        for (int l = 0; l < local.levelCount(); l++) {
            Volume a = local.readVolume(l), b = remote.readVolume(l);
            assertEquals(a.toString(), b.toString());
            assertEquals(a.data(), b.data(), "level " + l);
        }
        assertTrue(
                !Files.exists(folder.resolve("0/0.0.0")) && server.requests("0/0.0.0") == 1,
                "the corner chunk holds only zeros, so it was not written and its 404 read as the fill");
        assertEquals(VOLUME.data(), remote.readVolume(0).data());
    }

    @Test
    void aBodyLongerThanTheChunkBoundIsRefusedWithoutRetryWhateverItsLength() {
        int bound = Codec.ZLIB.maxStoredBytes(CHUNK_BYTES);
        server.on(CHUNK, (exchange, n) -> HostileServer.send(exchange, new byte[bound + 1], 0)); // chunked: no length
        VolumeException e = assertThrows(VolumeException.class, () -> level0().readChunk(0, 0, 0));
        assertTrue(e.getMessage().contains("more than the " + bound + " bytes the metadata allows"), e.getMessage());
        assertEquals(1, server.requests(CHUNK));
    }

    @Test
    void aContentLengthThatPromisesMoreThanTheBodyIsATruncationRetriedThenReported() {
        server.on(CHUNK, (exchange, n) -> {
            exchange.sendResponseHeaders(200, 1000);
            OutputStream out = exchange.getResponseBody();
            out.write(new byte[10]);
            out.flush();
            exchange.close(); // 990 bytes short: the server drops the connection
        });
        VolumeException e = assertThrows(VolumeException.class, () -> level0().readChunk(0, 0, 0));
        assertTrue(e.getMessage().contains("failed after 3 attempts"), e.getMessage());
        assertEquals(3, server.requests(CHUNK));
    }

    @Test
    void aBodyShorterThanItsChunkIsRefusedNamingTheChunk() {
        server.on(CHUNK, (exchange, n) -> HostileServer.send(exchange, Codec.zlib(new byte[100]), 0));
        VolumeException e = assertThrows(VolumeException.class, () -> level0().readChunk(0, 0, 0));
        assertTrue(
                e.getMessage().contains("chunk '0/0.0.0' decodes to 100 bytes, the chunk needs 1048576"),
                e.getMessage());
    }

    @Test
    void aSlowBodyTimesOutInsteadOfHanging() {
        server.on(CHUNK, (exchange, n) -> {
            exchange.sendResponseHeaders(200, 0);
            OutputStream out = exchange.getResponseBody();
            out.write(new byte[1]);
            out.flush();
            Thread.sleep(60_000);
        });
        ZarrArray array = level0();
        long start = System.nanoTime();
        VolumeException e = assertThrows(VolumeException.class, () -> array.readChunk(0, 0, 0));
        double seconds = (System.nanoTime() - start) / 1e9;
        assertTrue(e.getMessage().contains("no complete response within 1000 ms"), e.getMessage());
        // 3 attempts of 1 s and 30 ms of back-off; a hang would run into the JUnit timeout
        assertTrue(seconds >= 3 && seconds < 6, "took " + seconds + " s");
    }

    @Test
    void aServerThatIsGoneFailsAfterItsAttempts() {
        HttpStore store = new HttpStore(server.base(), LIMITS);
        server.close();
        VolumeException e = assertThrows(VolumeException.class, () -> store.read(".zattrs", 100));
        assertTrue(e.getMessage().startsWith(server.base() + ".zattrs: failed after 3 attempts"), e.getMessage());
    }

    @Test
    void aHugeShapeIsRefusedBeforeAnythingIsAllocated() {
        server.on("0/.zarray", (exchange, n) -> {
            byte[] body =
                    ("{\"zarr_format\":2,\"shape\":[1000000,1000000,1000000],\"chunks\":[64,64,64],\"dtype\":\"<u2\","
                                    + "\"compressor\":null,\"fill_value\":0,\"order\":\"C\",\"filters\":null}")
                            .getBytes();
            HostileServer.send(exchange, body, body.length);
        });
        VolumeException e = assertThrows(VolumeException.class, () -> level0());
        assertTrue(e.getMessage().contains("0/.zarray: field 'shape' asks for 2.0E18 bytes"), e.getMessage());
    }

    @Test
    void aMetadataDocumentPastItsBoundIsRefused() {
        server.on(".zattrs", (exchange, n) -> HostileServer.send(exchange, new byte[MetadataJson.MAX_BYTES + 1], 0));
        VolumeException e = assertThrows(VolumeException.class, () -> level0());
        assertTrue(e.getMessage().contains(".zattrs: the body holds more than the 1048576 bytes"), e.getMessage());
    }

    @Test
    void aRedirectToAnotherHostIsRefusedOneWithinTheStoreFollowed() {
        server.on(CHUNK, (exchange, n) -> {
            exchange.getResponseHeaders().add("Location", "http://localhost:" + server.port() + "/store/0/0.0.1");
            exchange.sendResponseHeaders(302, -1);
        });
        VolumeException e = assertThrows(VolumeException.class, () -> level0().readChunk(0, 0, 0));
        assertTrue(
                e.getMessage().contains("redirect to http://localhost:" + server.port() + "/store/0/0.0.1 refused"),
                e.getMessage());
        assertEquals(0, server.requests("0/0.0.1"));
        server.on(CHUNK, (exchange, n) -> {
            exchange.getResponseHeaders().add("Location", "/store/0/0.0.1");
            exchange.sendResponseHeaders(307, -1);
        });
        server.on("0/0.0.1", (exchange, n) -> HostileServer.send(exchange, Codec.zlib(new byte[CHUNK_BYTES]), 0));
        ByteBuffer chunk = level0().readChunk(0, 0, 0);
        assertEquals(CHUNK_BYTES, chunk.capacity());
        server.on(CHUNK, (exchange, n) -> {
            exchange.getResponseHeaders().add("Location", "/elsewhere/0.0.1");
            exchange.sendResponseHeaders(301, -1);
        });
        VolumeException outside = assertThrows(VolumeException.class, () -> level0().readChunk(0, 0, 0));
        assertTrue(outside.getMessage().contains("it leaves the store"), outside.getMessage());
    }

    @Test
    void serverErrorsAreRetriedWithBackOffThenTheChunkReads() throws Exception {
        byte[] stored = Files.readAllBytes(folder.resolve("0/1.1.1"));
        server.on("0/1.1.1", (exchange, n) -> {
            if (n <= 2) exchange.sendResponseHeaders(n == 1 ? 500 : 503, -1);
            else HostileServer.send(exchange, stored, stored.length);
        });
        ByteBuffer remote = level0().readChunk(1, 1, 1);
        assertEquals(OmeZarr.open(new LocalStore(folder)).level(0).array().readChunk(1, 1, 1), remote);
        assertEquals(3, server.requests("0/1.1.1"));
        server.on("0/1.1.1", (exchange, n) -> exchange.sendResponseHeaders(500, -1));
        VolumeException e = assertThrows(VolumeException.class, () -> level0().readChunk(1, 1, 1));
        assertTrue(e.getMessage().contains("failed after 3 attempts; last: HTTP 500"), e.getMessage());
        server.on("0/1.1.1", (exchange, n) -> exchange.sendResponseHeaders(403, -1));
        VolumeException forbidden = assertThrows(VolumeException.class, () -> level0().readChunk(1, 1, 1));
        assertTrue(forbidden.getMessage().contains("HTTP 403"), forbidden.getMessage());
        assertArrayEquals(stored, Files.readAllBytes(folder.resolve("0/1.1.1")));
    }
}
