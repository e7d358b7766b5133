package tiger.cli;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPInputStream;
import tiger.volume.io.BundledDatasets;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
            assertEquals(0, run("slice", "--volume", ENGINE.toString(), "--raw", "256", "256", "128", "uint8", "le",
                    "--axis", c[0], "--index", c[1], "--out", out.toString()).code);
            BufferedImage img = ImageIO.read(out.toFile());
            int n = Integer.parseInt(c[1]);
            for (int row = 0; row < img.getHeight(); row++) {
                for (int col = 0; col < img.getWidth(); col++) {
                    int i = c[0].equals("x") ? n : col, j = c[0].equals("y") ? n : (c[0].equals("x") ? col : row);
                    int k = c[0].equals("z") ? n : row;
                    int expected = raw[i + 256 * (j + 256 * k)] & 0xFF;
                    assertEquals(expected, img.getRaster().getSample(col, row, 0), c[0] + " slice pixel " + col + "," + row);
                }
            }
        }
    }

    @Test
    void infoAndRenderPrintOneJsonLine(@TempDir Path dir) throws Exception {
        Result info = run("info", "--volume", ENGINE.toString(), "--raw", "256", "256", "128", "uint8", "le");
        JsonObject o = JsonParser.parseString(info.out.strip()).getAsJsonObject();
        assertEquals(255, o.get("max").getAsDouble());
        assertEquals("uint8", o.get("type").getAsString());
        Path png = dir.resolve("r.png");
        Result render = run("render", "--volume", ENGINE.toString(), "--raw", "256", "256", "128", "uint8", "le",
                "--mode", "mip", "--size", "64", "48", "--frames", "3", "--out", png.toString());
        assertEquals(0, render.code, render.err);
        JsonObject r = JsonParser.parseString(render.out.strip()).getAsJsonObject();
        assertTrue(r.get("frame_ms").getAsDouble() > 0);
        assertTrue(r.get("samples").getAsLong() > 0);
        assertEquals(64, ImageIO.read(png.toFile()).getWidth());
    }

    @Test
    void badCommandLinesSayWhatIsWrong() throws Exception {
        Result r = run("render", "--volume", "x.nrrd", "--mode", "sideways", "--size", "8", "8", "--out", "x.png");
        assertEquals(2, r.code);
        assertTrue(r.err.contains("sideways"), r.err);
        Result missing = run("info", "--volume", "/no/such/file.nrrd");
        assertEquals(1, missing.code);
        assertTrue(missing.err.contains("/no/such/file.nrrd"), missing.err);
        assertEquals(2, run("info", "--volume", "a", "--frobnicate").code);
    }

    private record Result(int code, String out, String err) {}

    private static Result run(String... argv) {
        PrintStream out = System.out, err = System.err;
        ByteArrayOutputStream o = new ByteArrayOutputStream(), e = new ByteArrayOutputStream();
        System.setOut(new PrintStream(o, true, StandardCharsets.UTF_8));
        System.setErr(new PrintStream(e, true, StandardCharsets.UTF_8));
        try {
            int code = Main.run(argv);
            return new Result(code, o.toString(StandardCharsets.UTF_8), e.toString(StandardCharsets.UTF_8));
        } finally {
            System.setOut(out);
            System.setErr(err);
        }
    }
}
