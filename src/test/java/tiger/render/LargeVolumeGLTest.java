package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.OptionalInt;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The automatic choice of {@link VolumeUpload}: a volume longer than {@code GL_MAX_3D_TEXTURE_SIZE} (2048 on
 * llvmpipe) on one axis, which one texture cannot hold, renders as bricks of level 0 and matches the float64
 * reference within the contract's tolerance (RMSE 0.5/255, max 3/255 but for the rays float32 cannot count); a GPU
 * budget too small for level 0 takes a coarser level; one too small for any level is refused, naming the option.
 */
@Tag("gl")
class LargeVolumeGLTest {
    /** 2100×40×36: a rod along x with a wave along it and across it. */
    private static Volume rod() {
        return SyntheticVolumes.generate(2100, 40, 36, (i, j, k) ->
                (float) (0.5 + 0.25 * Math.sin(i / 37.0) + 0.25 * Math.cos((j - 20) * (k - 18) / 60.0)));
    }

    /** Looking across the rod, orthographic, so that it fills the image's width. */
    private static final Camera ACROSS = Camera.defaults().withOrbit(10, 25, 3).withOrthographic(0.3);

    @Test
    void aVolumeLongerThanTheTextureLimitRendersAsBricks() throws Exception {
        Volume v = rod();
        List<RenderSettings> cases = List.of(
                RenderSettings.builder(240, 72)
                        .camera(ACROSS)
                        .transferFunction1D(TestTransferFunctions.ramp1D())
                        .build(),
                RenderSettings.builder(240, 72)
                        .camera(ACROSS)
                        .mode(CompositingMode.MIP)
                        .build());
        ReferenceRenderer reference = new ReferenceRenderer(v);
        try (HeadlessRenderer gpu = HeadlessRenderer.open(v)) {
            assertEquals(OptionalInt.of(0), gpu.brickLevel(), "2100 > 2048 voxels along x: bricks of level 0");
            for (RenderSettings s : cases) {
                BufferedImage image = gpu.image(s);
                int shown = 0;
                for (int y = 0; y < image.getHeight(); y++) {
                    for (int x = 0; x < image.getWidth(); x++) if ((image.getRGB(x, y) & 0xFFFFFF) != 0) shown++;
                }
                boolean[] ill = IllConditionedRays.mask(v, s);
                ImageDifference d =
                        ImageDifference.of(image, reference.render(s).toImage(), ill);
                System.out.println("2100x40x36 as bricks, " + s.mode().cliName() + ": against the reference " + d
                        + " (max over all but " + IllConditionedRays.count(ill) + " rays), " + shown
                        + " pixels show the rod");
                assertTrue(shown > image.getWidth() * 4, "the rod shows across the image");
                assertTrue(d.rmse() <= 0.5 && d.max() <= 3, s.mode().cliName() + ": " + d);
            }
        }
    }

    @Test
    void aSmallBudgetTakesACoarserLevelAndTooSmallAOneIsRefused() {
        Volume v = SyntheticVolumes.marschnerLobb(130); // float32: one texture of 8.8 MB
        try (HeadlessRenderer gpu = HeadlessRenderer.open(v, false, 9_000_000)) {
            assertEquals(OptionalInt.empty(), gpu.brickLevel(), "it fits one texture");
        }
        // in bricks of 62 (64³ slots, 1 MiB as R32F): level 0 is 27 bricks, level 1 (65³) 8, level 2 (33³) one
        try (HeadlessRenderer gpu = HeadlessRenderer.open(v, false, 5_000_000)) {
            assertEquals(OptionalInt.of(2), gpu.brickLevel());
        }
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> HeadlessRenderer.open(v, false, 1000));
        assertTrue(e.getMessage().contains("--gpu-budget"), e.getMessage());
    }
}
