package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code ./tiger render} places a NIfTI file where its affine says without being asked (docs/rendering.md section
 * 7): the MNI avg152T1 template (VTKData, BSD-3-Clause, from ../shared/datasets), RAS with 2 mm voxels and its white
 * marks through every axial slice, an L over x_RAS = −68..−18 mm and an R over 6..52 mm, seen in MIP from the front.
 * The probes tell the right picture from its mirror: at x_RAS = −60 and +29 a mark, at −10 (between them) and +60
 * none; mirrored, each would show the other.
 */
@Tag("gl")
class OrientedCliGLTest {
    private static final int W = 182, H = 64;

    @Test
    void renderShowsThePatientsLeftOnTheScreensRightFromTheFront(@TempDir Path dir) throws Exception {
        Path file = Path.of(
                System.getProperty("tiger.shared", "../shared"), "datasets", "avg152T1", "avg152T1_RL_nifti.nii.gz");
        assumeTrue(Files.isRegularFile(file), "shared dataset missing: " + file.toAbsolutePath());
        Path out = dir.resolve("front.png");
        CliRun r = CliRun.of(
                "render",
                "--volume",
                file.toString(),
                "--mode",
                "mip",
                "--size",
                Integer.toString(W),
                Integer.toString(H),
                "--azimuth",
                "0",
                "--elevation",
                "0",
                "--ortho",
                "1.2",
                "--out",
                out.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage image = ImageIO.read(out.toFile());
        double[][] probes = {{-60, 1}, {29, 1}, {-10, 0}, {60, 0}}; // x_RAS in mm, and whether a mark is there
        for (double[] p : probes) {
            // the box's largest side is 109 voxels of 2 mm; x_D = −x_RAS/218, the view's half-width 0.6·W/H
            double ndc = -p[0] / 218 / (0.6 * W / H);
            int column = (int) Math.round((ndc + 1) / 2 * W - 0.5);
            int grey = image.getRGB(column, H / 2) & 0xFF;
            String at = "x_RAS " + p[0] + " mm, column " + column + ": grey " + grey;
            assertTrue(p[1] == 1 ? grey >= 254 : grey <= 249, (p[1] == 1 ? "a mark belongs at " : "no mark at ") + at);
        }
    }
}
