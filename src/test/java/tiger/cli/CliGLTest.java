package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.awt.image.BufferedImage;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPInputStream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.io.BundledDatasets;

/** The launcher's commands, run in-process on real data, against an independent reading of the file. */
@Tag("gl")
class CliGLTest {
    /** The bundled engine CT, gzip-compressed raw: the commands read it as a user would, the test unzips it. */
    private static final Path ENGINE = BundledDatasets.ENGINE;

    @Test
    void sliceOfTheEngineIsTheFileItself(@TempDir Path dir) throws Exception {
        byte[] raw;
        try (InputStream in = new GZIPInputStream(Files.newInputStream(ENGINE))) {
            raw = in.readAllBytes();
        }
        // v = (s - 0)/(255 - 0), written as round(255 v): the stored byte itself
        for (String[] c : new String[][] {{"z", "64"}, {"y", "0"}, {"x", "255"}}) {
            Path out = dir.resolve("slice-" + c[0] + ".png");
            assertEquals(
                    0,
                    run(
                                    "slice",
                                    "--volume",
                                    ENGINE.toString(),
                                    "--raw",
                                    "256",
                                    "256",
                                    "128",
                                    "uint8",
                                    "le",
                                    "--axis",
                                    c[0],
                                    "--index",
                                    c[1],
                                    "--out",
                                    out.toString())
                            .code());
            BufferedImage img = ImageIO.read(out.toFile());
            int n = Integer.parseInt(c[1]);
            for (int row = 0; row < img.getHeight(); row++) {
                for (int col = 0; col < img.getWidth(); col++) {
                    int i = c[0].equals("x") ? n : col, j = c[0].equals("y") ? n : (c[0].equals("x") ? col : row);
                    int k = c[0].equals("z") ? n : row;
                    int expected = raw[i + 256 * (j + 256 * k)] & 0xFF;
                    assertEquals(
                            expected, img.getRaster().getSample(col, row, 0), c[0] + " slice pixel " + col + "," + row);
                }
            }
        }
    }

    @Test
    void infoAndRenderPrintOneJsonLine(@TempDir Path dir) throws Exception {
        CliRun info = run("info", "--volume", ENGINE.toString(), "--raw", "256", "256", "128", "uint8", "le");
        JsonObject o = JsonParser.parseString(info.out().strip()).getAsJsonObject();
        assertEquals(255, o.get("max").getAsDouble());
        assertEquals("uint8", o.get("type").getAsString());
        Path png = dir.resolve("r.png");
        CliRun render = run(
                "render",
                "--volume",
                ENGINE.toString(),
                "--raw",
                "256",
                "256",
                "128",
                "uint8",
                "le",
                "--mode",
                "mip",
                "--size",
                "64",
                "48",
                "--frames",
                "3",
                "--out",
                png.toString());
        assertEquals(0, render.code(), render.err());
        JsonObject r = JsonParser.parseString(render.out().strip()).getAsJsonObject();
        assertTrue(r.get("frame_ms").getAsDouble() > 0);
        assertTrue(r.get("samples").getAsLong() > 0);
        assertEquals(64, ImageIO.read(png.toFile()).getWidth());
    }

    @Test
    void renderCropsAndClipsWithRepeatedPlanes(@TempDir Path dir) throws Exception {
        String[] volume = {
            "render",
            "--volume",
            ENGINE.toString(),
            "--raw",
            "256",
            "256",
            "128",
            "uint8",
            "le",
            "--mode",
            "mip",
            "--size",
            "48",
            "48",
            "--out",
            dir.resolve("c.png").toString()
        };
        CliRun whole = run(volume);
        CliRun cut = run(CliRun.concat(
                volume, "--crop", "0", "0.5", "0.1", "0.9", "0", "1", "--clip", "0", "0", "1", "0.1", "--clip", "1",
                "1", "0", "-0.05"));
        assertEquals(0, cut.code(), cut.err());
        JsonObject settings =
                JsonParser.parseString(cut.out().strip()).getAsJsonObject().getAsJsonObject("settings");
        assertEquals(0.5, settings.getAsJsonArray("crop").get(1).getAsDouble());
        assertEquals(2, settings.getAsJsonArray("clip").size());
        assertEquals(
                -0.05,
                settings.getAsJsonArray("clip").get(1).getAsJsonArray().get(3).getAsDouble());
        long samplesWhole = JsonParser.parseString(whole.out().strip())
                .getAsJsonObject()
                .get("samples")
                .getAsLong();
        long samplesCut = JsonParser.parseString(cut.out().strip())
                .getAsJsonObject()
                .get("samples")
                .getAsLong();
        assertTrue(
                samplesCut < samplesWhole / 2,
                "the cut volume takes fewer samples: " + samplesCut + " of " + samplesWhole);
        CliRun empty = run(CliRun.concat(volume, "--crop", "0", "1", "0.6", "0.6", "0", "1"));
        assertEquals(2, empty.code());
        assertTrue(empty.err().contains("--crop") && empty.err().contains("along Y"), empty.err());
        CliRun flat = run(CliRun.concat(volume, "--clip", "0", "0", "0", "1"));
        assertEquals(2, flat.code());
        assertTrue(flat.err().contains("--clip") && flat.err().contains("non-zero normal"), flat.err());
        CliRun tooFew = run(CliRun.concat(volume, "--clip", "0", "1", "0.5"));
        assertTrue(tooFew.code() == 2 && tooFew.err().contains("--clip takes 4"), tooFew.err());
        assertTrue(
                run(CliRun.concat(volume, "--size", "8", "8")).err().contains("given twice"),
                "a single option given twice");
    }

    @Test
    void renderShowsIsosurfaces(@TempDir Path dir) throws Exception {
        String[] volume = {
            "render",
            "--volume",
            ENGINE.toString(),
            "--raw",
            "256",
            "256",
            "128",
            "uint8",
            "le",
            "--mode",
            "iso",
            "--size",
            "48",
            "48",
            "--out",
            dir.resolve("i.png").toString()
        };
        CliRun iso = run(CliRun.concat(
                volume, "--iso", "0.7", "1", "0.8", "0.6", "1", "--iso", "0.3", "0.4", "0.6", "1", "0.3", "--shade"));
        assertEquals(0, iso.code(), iso.err());
        JsonObject settings =
                JsonParser.parseString(iso.out().strip()).getAsJsonObject().getAsJsonObject("settings");
        assertEquals(2, settings.getAsJsonArray("iso").size());
        assertEquals("none", settings.get("tf").getAsString());
        CliRun none = run(volume);
        assertTrue(none.code() == 2 && none.err().contains("--iso VALUE R G B A"), none.err());
        CliRun tooFew = run(CliRun.concat(volume, "--iso", "0.5", "1", "1"));
        assertTrue(tooFew.code() == 2 && tooFew.err().contains("--iso takes 5"), tooFew.err());
        CliRun bright = run(CliRun.concat(volume, "--iso", "0.5", "1", "1", "1.5", "1"));
        assertTrue(
                bright.code() == 2
                        && bright.err().contains("--iso")
                        && bright.err().contains("R G B A"),
                bright.err());
    }

    @Test
    void badCommandLinesSayWhatIsWrong() throws Exception {
        CliRun r = run("render", "--volume", "x.nrrd", "--mode", "sideways", "--size", "8", "8", "--out", "x.png");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("sideways"), r.err());
        CliRun missing = run("info", "--volume", "/no/such/file.nrrd");
        assertEquals(1, missing.code());
        assertTrue(missing.err().contains("/no/such/file.nrrd"), missing.err());
        assertEquals(2, run("info", "--volume", "a", "--frobnicate").code());
    }

    /** --classification: pre-integrated where it is defined, its refusal naming the options elsewhere. */
    @Test
    void renderPreIntegratesOrSaysWhereItCannot(@TempDir Path dir) throws Exception {
        String png = dir.resolve("p.png").toString(), engine = ENGINE.toString();
        String[] volume = {
            "render", "--volume", engine, "--raw", "256", "256", "128", "uint8", "le", "--size", "32", "32"
        };
        CliRun pre = run(CliRun.concat(volume, "--mode", "btf", "--classification", "preintegrated", "--out", png));
        assertEquals(0, pre.code(), pre.err());
        JsonObject settings =
                JsonParser.parseString(pre.out().strip()).getAsJsonObject().getAsJsonObject("settings");
        assertEquals("preintegrated", settings.get("classification").getAsString());
        CliRun mip = run(CliRun.concat(volume, "--mode", "mip", "--classification", "preintegrated", "--out", png));
        assertEquals(2, mip.code());
        assertTrue(mip.err().contains("--classification preintegrated applies to --mode ftb and btf"), mip.err());
        CliRun shaded = run(
                CliRun.concat(volume, "--mode", "ftb", "--shade", "--classification", "preintegrated", "--out", png));
        assertEquals(2, shaded.code());
        assertTrue(shaded.err().contains("--shade"), shaded.err());
    }

    private static CliRun run(String... argv) {
        return CliRun.of(argv);
    }
}
