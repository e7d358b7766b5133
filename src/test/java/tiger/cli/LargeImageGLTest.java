package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.render.ImageDifference;

/**
 * The example: a 3072×2614 single frame (a DICOM image that size was refused, for exceeding {@code
 * GL_MAX_3D_TEXTURE_SIZE} = 2048 on llvmpipe) through {@code ./tiger render}, here as a raw uint16 file. It renders as
 * bricks and matches {@code --reference}: the contract's RMSE 0.5/255, max 3/255.
 */
@Tag("gl")
class LargeImageGLTest {
    @Test
    void aFrameWiderThanTheTextureLimitRenders(@TempDir Path dir) throws Exception {
        int nx = 3072, ny = 2614;
        ByteBuffer raw = ByteBuffer.allocate(2 * nx * ny).order(ByteOrder.LITTLE_ENDIAN);
        for (int j = 0; j < ny; j++) {
            for (int i = 0; i < nx; i++) {
                double r = Math.hypot(i - nx / 2.0, j - ny / 2.0);
                raw.putShort((short) (2000 + 1500 * Math.cos(r / 90) + 400 * Math.sin(i / 50.0)));
            }
        }
        Path file = dir.resolve("frame.raw");
        Files.write(file, raw.array());
        String[] common = {
            "render",
            "--volume",
            file.toString(),
            "--raw",
            "3072",
            "2614",
            "1",
            "uint16",
            "le",
            "--mode",
            "mip",
            "--size",
            "160",
            "128"
        };
        CliRun gpu =
                CliRun.of(CliRun.concat(common, "--out", dir.resolve("gpu.png").toString()));
        assertEquals(0, gpu.code(), gpu.err());
        assertTrue(gpu.out().contains("\"brick_level\":0"), gpu.out());
        CliRun cpu = CliRun.of(CliRun.concat(
                common, "--reference", "--out", dir.resolve("cpu.png").toString()));
        assertEquals(0, cpu.code(), cpu.err());
        BufferedImage a = ImageIO.read(dir.resolve("gpu.png").toFile()),
                b = ImageIO.read(dir.resolve("cpu.png").toFile());
        ImageDifference d = ImageDifference.of(a, b);
        System.out.println("3072x2614x1 as bricks against the reference: " + d);
        assertTrue(d.rmse() <= 0.5 && d.max() <= 3, d.toString());
        assertTrue(
                ImageDifference.of(a, new BufferedImage(160, 128, BufferedImage.TYPE_INT_RGB))
                                .rmse()
                        > 10,
                "it shows");
    }
}
