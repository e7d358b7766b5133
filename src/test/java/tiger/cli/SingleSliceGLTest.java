package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A volume of one slice (a 2D image, as 48 of the field's DICOM and NIfTI test files are) through {@code ./tiger
 * slice} on every axis: the slice effect used to start at {@code nz/2 = 0.5} and refuse every such volume.
 */
@Tag("gl")
class SingleSliceGLTest {
    @Test
    void everyAxisOfASingleSliceVolumeDrawsItsVoxels(@TempDir Path dir) throws Exception {
        int nx = 5, ny = 4;
        byte[] raw = new byte[nx * ny];
        for (int n = 0; n < raw.length; n++) raw[n] = (byte) (n * 13);
        raw[0] = 0;
        raw[1] = (byte) 255; // the range 0..255, so that round(255 v) is the stored byte itself
        Path file = dir.resolve("image.raw");
        Files.write(file, raw);
        for (String[] c : new String[][] {{"z", "0", "5", "4"}, {"y", "3", "5", "1"}, {"x", "2", "4", "1"}}) {
            Path out = dir.resolve("slice-" + c[0] + ".png");
            assertEquals(
                    0,
                    run(
                            "slice",
                            "--volume",
                            file.toString(),
                            "--raw",
                            "5",
                            "4",
                            "1",
                            "uint8",
                            "le",
                            "--axis",
                            c[0],
                            "--index",
                            c[1],
                            "--out",
                            out.toString()),
                    c[0]);
            BufferedImage img = ImageIO.read(out.toFile());
            assertEquals(Integer.parseInt(c[2]), img.getWidth(), c[0] + " width");
            assertEquals(Integer.parseInt(c[3]), img.getHeight(), c[0] + " height");
            int n = Integer.parseInt(c[1]);
            for (int col = 0; col < img.getWidth(); col++) {
                for (int row = 0; row < img.getHeight(); row++) {
                    // x slices show (j, k), y slices (i, k), z slices (i, j); k is 0 throughout
                    int i = c[0].equals("x") ? n : col, j = c[0].equals("x") ? col : c[0].equals("y") ? n : row;
                    assertEquals(
                            raw[i + nx * j] & 0xFF,
                            img.getRaster().getSample(col, row, 0),
                            c[0] + " pixel " + col + "," + row);
                }
            }
        }
    }

    private static int run(String... argv) {
        return CliRun.of(argv).code();
    }
}
