package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.bench.StoreServer;
import tiger.render.ImageDifference;
import tiger.volume.io.BundledDatasets;
import tiger.volume.zarr.OmeZarrWriter;

/**
 * {@code ./tiger render --stream}: the engine (256×256×128 uint8) written by {@link OmeZarrWriter}, rendered out of
 * core through a host cache of 4 MiB, 16 of its 75 level-0 bricks of 62³ (64³ with the apron, 256 KiB), equals
 * {@code ./tiger render} of the same store read whole (one texture) within the bricked path's tolerance: RMSE
 * 0.05/255, max 1/255, the float32 rounding of the atlas's texture coordinates ({@code BrickedGLTest}). A host budget
 * too small for one brick and the precomputed gradients out of core cannot have are refused naming the option; the
 * same store served over HTTP ({@link StoreServer}) streams to the same image within that tolerance.
 */
@Tag("gl")
class StreamedRenderGLTest {
    private static final int LEVEL0_BRICKS = 5 * 5 * 3, BRICK_BYTES = 64 * 64 * 64;

    @Test
    void aStreamedStoreRendersTheInCoreImage(@TempDir Path dir) throws Exception {
        Path store = dir.resolve("engine.ome.zarr");
        OmeZarrWriter.write(BundledDatasets.engine(), store);
        for (String mode : new String[] {"ftb", "mip"}) {
            String[] common = {"render", "--volume", store.toString(), "--mode", mode, "--size", "160", "128"};
            Path streamedPng = dir.resolve(mode + "-streamed.png"), inCorePng = dir.resolve(mode + "-in-core.png");
            CliRun streamed =
                    CliRun.of(CliRun.concat(common, "--stream", "--host-budget", "4", "--out", streamedPng.toString()));
            assertEquals(0, streamed.code(), streamed.err());
            CliRun inCore = CliRun.of(CliRun.concat(common, "--out", inCorePng.toString()));
            assertEquals(0, inCore.code(), inCore.err());
            JsonObject json = JsonParser.parseString(streamed.out().trim()).getAsJsonObject();
            JsonObject s = json.getAsJsonObject("streamed");
            assertEquals("omero window", json.get("value_range_from").getAsString());
            assertEquals("[0.0,255.0]", json.get("value_range").toString(), "the engine's range, from the window");
            assertTrue(s.get("bricks").getAsLong() >= LEVEL0_BRICKS, "every brick of level 0 came through: " + s);
            assertEquals(
                    s.get("bricks").getAsLong() * BRICK_BYTES,
                    s.get("bytes_fetched").getAsLong());
            long peak = s.get("peak_host_bytes").getAsLong();
            assertTrue(peak > 0 && peak <= 4 << 20, "within the host budget: " + s);
            assertEquals(s.get("pyramid_bricks"), s.get("resident_bricks"), "the whole pyramid on the GPU: " + s);
            assertTrue(s.get("frames_to_settle").getAsInt() > 1, "the bricks arrived over frames: " + s);
            BufferedImage a = ImageIO.read(streamedPng.toFile()), b = ImageIO.read(inCorePng.toFile());
            ImageDifference d = ImageDifference.of(a, b);
            System.out.println(mode + " streamed " + s + " against in core: " + d);
            assertTrue(d.rmse() <= 0.05 && d.max() <= 1, mode + ": " + d);
            assertTrue(
                    ImageDifference.of(a, new BufferedImage(160, 128, BufferedImage.TYPE_INT_RGB))
                                    .rmse()
                            > 5,
                    "the engine shows");
        }
        try (StoreServer server = new StoreServer(store, 2)) {
            Path overHttp = dir.resolve("mip-http.png");
            CliRun http = CliRun.of(
                    "render",
                    "--volume",
                    server.uri().toString(),
                    "--mode",
                    "mip",
                    "--size",
                    "160",
                    "128",
                    "--stream",
                    "--host-budget",
                    "4",
                    "--out",
                    overHttp.toString());
            assertEquals(0, http.code(), http.err());
            ImageDifference d = ImageDifference.of(
                    ImageIO.read(overHttp.toFile()),
                    ImageIO.read(dir.resolve("mip-in-core.png").toFile()));
            System.out.println("mip streamed over HTTP (" + server.requests() + " requests) against in core: " + d);
            assertTrue(d.rmse() <= 0.05 && d.max() <= 1, "over HTTP: " + d);
        }
        CliRun partial = CliRun.of(CliRun.concat(
                new String[] {"render", "--volume", store.toString(), "--mode", "mip", "--size", "64", "64"},
                "--stream",
                "--gpu-budget",
                "12",
                "--out",
                dir.resolve("partial.png").toString()));
        assertEquals(0, partial.code(), partial.err());
        System.out.println("a 12 MiB GPU budget: " + partial.err().trim());
        assertTrue(partial.err().contains("--gpu-budget"), "a warning that the pyramid did not fit: " + partial.err());
        String[] shaded = {"render", "--volume", store.toString(), "--mode", "ftb", "--size", "16", "16", "--stream"};
        CliRun tiny = CliRun.of(CliRun.concat(
                shaded, "--host-budget", "0.1", "--out", dir.resolve("x.png").toString()));
        assertEquals(2, tiny.code(), tiny.out());
        assertTrue(tiny.err().contains(store.toString()) && tiny.err().contains("--host-budget"), tiny.err());
        CliRun precomputed = CliRun.of(CliRun.concat(
                shaded,
                "--shade",
                "--gradient",
                "precomputed",
                "--out",
                dir.resolve("y.png").toString()));
        assertEquals(2, precomputed.code(), precomputed.out());
        assertTrue(precomputed.err().contains("--gradient shader"), precomputed.err());
    }

    @Test
    void aStoreWithNoWindowTakesTheCoarsestLevelsRangeAndSaysSo(@TempDir Path dir) throws Exception {
        Path store = dir.resolve("engine.ome.zarr");
        OmeZarrWriter.write(BundledDatasets.engine(), store);
        Path attributes = store.resolve(".zattrs");
        JsonObject zattrs = JsonParser.parseString(Files.readString(attributes)).getAsJsonObject();
        assertTrue(zattrs.remove("omero") != null, "the writer kept a window to remove");
        Files.writeString(attributes, zattrs.toString());
        String[] common = {"render", "--volume", store.toString(), "--mode", "mip", "--size", "96", "96"};
        Path streamedPng = dir.resolve("streamed.png"), inCorePng = dir.resolve("in-core.png");
        CliRun streamed = CliRun.of(CliRun.concat(common, "--stream", "--out", streamedPng.toString()));
        assertEquals(0, streamed.code(), streamed.err());
        assertTrue(streamed.err().contains("no omero window") && streamed.err().contains("--range"), streamed.err());
        JsonObject json = JsonParser.parseString(streamed.out().trim()).getAsJsonObject();
        assertEquals(
                "coarsest level (an estimate)", json.get("value_range_from").getAsString());
        double lo = json.getAsJsonArray("value_range").get(0).getAsDouble(),
                hi = json.getAsJsonArray("value_range").get(1).getAsDouble();
        // a level of means lies within the data's range, [0, 255]
        assertTrue(0 <= lo && lo < hi && hi <= 255, lo + " .. " + hi);
        CliRun inCore = CliRun.of(CliRun.concat(
                common, "--range", Double.toString(lo), Double.toString(hi), "--out", inCorePng.toString()));
        assertEquals(0, inCore.code(), inCore.err());
        ImageDifference d = ImageDifference.of(ImageIO.read(streamedPng.toFile()), ImageIO.read(inCorePng.toFile()));
        System.out.println("no window: range " + lo + " .. " + hi + ", against in core with that --range: " + d);
        assertTrue(d.rmse() <= 0.05 && d.max() <= 1, d.toString());
    }
}
