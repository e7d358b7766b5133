package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.core.GLTestContext;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.brick.CachedBrickFeed;
import tiger.volume.brick.OmeZarrBrickSource;

/**
 * A volume that is never in the renderer's memory: the engine written as an OME-Zarr pyramid, the {@link
 * BrickedVolume} made from the store's bricks and metadata alone (grid, spacing, rescale, and the value range from
 * omero's window, which the writer sets to the data's), streamed through a {@link CachedBrickFeed}. Once no brick is pending the image is the in-core one-texture image of the same data and range
 * within the bricked path's tolerance ({@link BrickedGLTest#bricksRenderTheOneTextureImage}: RMSE 0.05/255, max
 * 1/255, the float32 rounding of the atlas's texture coordinates), and empty-space skipping, whose blocks are level
 * 0's bricks bounded by the ranges of the bricks read, is exact: bit-identical to the frame without it, in fewer
 * samples.
 */
@Tag("gl")
class OutOfCoreGLTest {
    private static final int SIZE = 160;

    @Test
    void aStoreWithNoVolumeInMemoryRendersTheInCoreImageAndSkipsExactly(@TempDir Path dir) throws Exception {
        Volume v = RealDataGLTest.engine();
        OmeZarrBrickSource source = StreamedStoreGLTest.storeOf(v, dir);
        int[] n = source.dimensions(0);
        double[] spacing = source.image().level(0).scale();
        // all from the store's metadata: the grid, the spacing, the rescale and omero's window (the data's range)
        ValueRange range = source.image().valueRange().orElseThrow();
        assertEquals(ValueRange.of(v), range);
        BrickedVolume bricks = new BrickedVolume(
                source,
                VolumeBox.of(n[0], n[1], n[2], spacing[0], spacing[1], spacing[2]),
                source.image().slope(),
                source.image().intercept(),
                range,
                StreamedStoreGLTest.PAYLOAD,
                1L << 30);
        List<RenderSettings> cases = List.of(
                RenderSettings.builder(SIZE, SIZE)
                        .transferFunction1D(TestTransferFunctions.ramp1D())
                        .build(),
                RenderSettings.builder(SIZE, SIZE)
                        .transferFunction1D(TransferFunctionPresets.highBand().bake(256))
                        .build(),
                RenderSettings.builder(SIZE, SIZE).mode(CompositingMode.MIP).build());
        long brickBytes = bricks.layout().slotTexels() * v.type().bytes();
        List<BufferedImage> streamed = new ArrayList<>();
        List<String> skipping = new ArrayList<>();
        try (CachedBrickFeed feed =
                new CachedBrickFeed(source, bricks.layout(), StreamedStoreGLTest.HOST_BRICKS * brickBytes, 2)) {
            GLTestContext.get().call(gl -> {
                VolumeRenderer renderer = null;
                try {
                    assertTrue(bricks.valueBounds().isEmpty(), "no bounds before a brick of level 0 is read");
                    bricks.stream(gl, feed, StreamedStoreGLTest.BRICKS_A_FRAME * brickBytes, -1e300);
                    renderer = new VolumeRenderer(gl, bricks);
                    renderer.countRays(true);
                    renderer.useProjectionLeaps(true);
                    long deadline = System.nanoTime() + StreamedStoreGLTest.WAIT_NS;
                    for (RenderSettings s : cases) {
                        do {
                            renderer.render(gl, s);
                            if (bricks.pending() > 0) Thread.sleep(2);
                        } while (bricks.pending() > 0 && System.nanoTime() < deadline);
                        assertEquals(
                                0,
                                bricks.pending(),
                                "every brick arrived within " + StreamedStoreGLTest.WAIT_NS / 1_000_000_000L + " s");
                        FrameAccount with = renderer.render(gl, s);
                        BufferedImage a = renderer.image(gl);
                        long sa = renderer.statistics(gl).samples();
                        renderer.render(gl, s.toBuilder().skipEmptySpace(false).build());
                        long sb = renderer.statistics(gl).samples();
                        ImageDifference d = ImageDifference.of(a, renderer.image(gl));
                        String label = s.mode().cliName() + " " + cases.indexOf(s);
                        skipping.add(label + ": occupied " + with.occupiedFraction() + ", samples " + sa + " with the"
                                + " skip, " + sb + " without, " + d);
                        assertTrue(with.emptySpaceSkipping(), label + ": skipping engaged");
                        assertEquals(0, d.max(), label + ": skipping is bit-identical, " + d);
                        assertTrue(sa < sb, label + ": skipping takes fewer samples, " + sa + " vs " + sb);
                        streamed.add(a);
                    }
                    assertEquals(Optional.of(ValueRange.of(v)), bricks.valueBounds(), "every brick read");
                    RenderSettings twoD = RenderSettings.builder(SIZE, SIZE)
                            .transferFunction2D(TestTransferFunctions.boundaries2D())
                            .build();
                    VolumeRenderer r = renderer;
                    IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> r.render(gl, twoD));
                    assertTrue(
                            e.getMessage().contains(source.location())
                                    && e.getMessage().contains("1D"),
                            e.getMessage());
                    return null;
                } finally {
                    if (renderer != null) renderer.dispose(gl);
                    bricks.dispose(gl);
                }
            });
        }
        skipping.forEach(System.out::println);
        List<BufferedImage> inCore = BrickedGLTest.render(v, cases, null);
        for (int c = 0; c < cases.size(); c++) {
            ImageDifference d = ImageDifference.of(streamed.get(c), inCore.get(c));
            System.out.println(cases.get(c).mode().cliName() + " " + c + " against in core: " + d);
            assertTrue(d.rmse() <= 0.05 && d.max() <= 1, c + " against in core: " + d);
        }
    }
}
