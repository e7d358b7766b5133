package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.core.GLTestContext;
import tiger.volume.Volume;
import tiger.volume.brick.BrickCache;
import tiger.volume.brick.CachedBrickFeed;
import tiger.volume.brick.OmeZarrBrickSource;
import tiger.volume.zarr.LocalStore;
import tiger.volume.zarr.OmeZarrWriter;

/**
 * Out of core end to end: the engine written as an OME-Zarr pyramid, its bricks read by a {@link CachedBrickFeed}'s
 * background loaders under a host budget smaller than the bricks a frame needs, uploaded a few a frame. Once no
 * brick is pending the image is the in-core one-texture image within the bricked path's tolerance ({@link
 * BrickedGLTest#bricksRenderTheOneTextureImage}: RMSE 0.05/255, max 1/255, the float32 rounding of the atlas's
 * texture coordinates) and the float64 reference within the contract's (RMSE 0.5/255, max 3/255 over the rays float32
 * can count).
 */
@Tag("gl")
class StreamedStoreGLTest {
    private static final int SIZE = 192;
    /** Bricks, the bricks uploaded a frame and the host cache's bricks of the streamed tests. */
    static final int PAYLOAD = 30, BRICKS_A_FRAME = 16, HOST_BRICKS = 48;
    /** How long the streamed tests wait for every brick: a bound against a hang, not a timing (they took 29-72 s under load 12). */
    static final long WAIT_NS = 240_000_000_000L;

    @Test
    void aStoreStreamedThroughTheCacheRendersTheInCoreImage(@TempDir Path dir) throws Exception {
        Volume v = RealDataGLTest.engine();
        OmeZarrBrickSource source = storeOf(v, dir);
        assertTrue(source.levelCount() > 1, "a pyramid to fall back on");
        List<RenderSettings> cases = List.of(
                RenderSettings.builder(SIZE, SIZE)
                        .transferFunction1D(TestTransferFunctions.ramp1D())
                        .build(),
                RenderSettings.builder(SIZE, SIZE).mode(CompositingMode.MIP).build());
        BrickedVolume bricks = new BrickedVolume(v, source, PAYLOAD, 1L << 30);
        long brickBytes = bricks.layout().slotTexels() * v.type().bytes();
        int[] frames = new int[cases.size()];
        List<BrickCache.Statistics> stats = new ArrayList<>();
        List<BufferedImage> streamed;
        try (CachedBrickFeed feed = new CachedBrickFeed(source, bricks.layout(), HOST_BRICKS * brickBytes, 2)) {
            streamed = GLTestContext.get().call(gl -> {
                VolumeRenderer renderer = null;
                try {
                    bricks.stream(gl, feed, BRICKS_A_FRAME * brickBytes, -1e300);
                    int coarsest = bricks.layout().brickCount(bricks.layout().levelCount() - 1);
                    // llvmpipe zeroes a texture as it allocates it: the atlas grows as views need slots
                    assertEquals(coarsest, bricks.slots(), "the atlas starts with the coarsest level");
                    renderer = new VolumeRenderer(gl, bricks);
                    List<BufferedImage> out = new ArrayList<>();
                    long deadline = System.nanoTime() + WAIT_NS;
                    for (int c = 0; c < cases.size(); c++) {
                        do {
                            renderer.render(gl, cases.get(c));
                            frames[c]++;
                            if (bricks.pending() > 0) Thread.sleep(2);
                        } while (bricks.pending() > 0 && System.nanoTime() < deadline);
                        out.add(renderer.image(gl));
                        stats.add(feed.statistics());
                    }
                    int level0 = bricks.layout().brickCount(0);
                    assertTrue(
                            bricks.slots() >= bricks.residentCount() && bricks.residentCount() > level0,
                            "the atlas grew to hold level 0 and its fallbacks: " + bricks.slots() + " slots, "
                                    + bricks.residentCount() + " resident");
                    return out;
                } finally {
                    if (renderer != null) renderer.dispose(gl);
                    bricks.dispose(gl);
                }
            });
        }
        int level0 = bricks.layout().brickCount(0);
        BrickCache.Statistics s = stats.get(stats.size() - 1);
        System.out.println("streamed " + v + " from " + source.location() + ": " + level0 + " bricks of level 0, "
                + frames[0] + " then " + frames[1] + " frames, " + s);
        assertEquals(0, bricks.pending(), "every brick arrived within " + WAIT_NS / 1_000_000_000L + " s");
        assertTrue(frames[0] >= (level0 + BRICKS_A_FRAME - 1) / BRICKS_A_FRAME, "a few bricks a frame");
        assertEquals(1, frames[1], "the second view needs no new brick");
        assertTrue(s.peakBytes() <= s.budgetBytes() && s.failedBricks() == 0, s.toString());
        assertTrue(s.bytesFetched() >= level0 * brickBytes, "level 0 came through the cache: " + s);
        List<BufferedImage> inCore = BrickedGLTest.render(v, cases, null);
        ReferenceRenderer reference = new ReferenceRenderer(v);
        for (int c = 0; c < cases.size(); c++) {
            ImageDifference d = ImageDifference.of(streamed.get(c), inCore.get(c));
            ImageDifference r = ImageDifference.of(
                    streamed.get(c),
                    reference.render(cases.get(c)).toImage(),
                    IllConditionedRays.mask(v, cases.get(c)));
            String label = cases.get(c).mode().cliName();
            System.out.println(label + ": against in core " + d + ", against the reference " + r);
            assertTrue(d.rmse() <= 0.05 && d.max() <= 1, label + " against in core: " + d);
            assertTrue(r.rmse() <= 0.5 && r.max() <= 3, label + " against the reference: " + r);
        }
    }

    /** {@return {@code v} written as an OME-Zarr pyramid in {@code dir}, opened as a brick source} */
    static OmeZarrBrickSource storeOf(Volume v, Path dir) throws Exception {
        Path store = dir.resolve("engine.ome.zarr");
        OmeZarrWriter.write(v, store);
        return OmeZarrBrickSource.open(new LocalStore(store));
    }
}
