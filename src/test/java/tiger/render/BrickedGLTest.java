package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.brick.SynchronousBrickFeed;
import tiger.volume.brick.VolumeBrickSource;

/**
 * The bricked path (BrickedVolume: atlas, page table, raycast/bricked.glsl) against the one-texture path and the
 * float64 reference. Bricks of 14 and 30 voxels put many brick faces across every ray. A read inside a brick touches
 * the same voxels with the same weights as the one-texture read, only its texture coordinate is computed another
 * way (slot origin plus offset in the atlas, against p·n), so the two differ by float32 rounding of the filter
 * weights: tolerance RMSE 0.05/255 and max 1/255 against the one-texture image, and the contract's RMSE 0.5/255,
 * max 3/255 against the reference (the max leaving out the rays float32 cannot count, {@link IllConditionedRays}).
 */
@Tag("gl")
class BrickedGLTest {
    private static final int SIZE = 192;

    /** The cases of the issue: ftb, mip, shaded ftb, 2D TF. */
    private static List<RenderSettings> cases() {
        return List.of(
                RenderSettings.builder(SIZE, SIZE)
                        .transferFunction1D(TestTransferFunctions.ramp1D())
                        .build(),
                RenderSettings.builder(SIZE, SIZE).mode(CompositingMode.MIP).build(),
                RenderSettings.builder(SIZE, SIZE)
                        .transferFunction1D(TestTransferFunctions.ramp1D())
                        .shading(Shading.DEFAULT)
                        .build(),
                RenderSettings.builder(SIZE, SIZE)
                        .transferFunction2D(TestTransferFunctions.boundaries2D())
                        .build());
    }

    private static final String[] NAMES = {"ftb", "mip", "ftb shaded", "ftb 2D TF"};

    @Test
    void bricksRenderTheOneTextureImage() throws Exception {
        Volume[] volumes = {SyntheticVolumes.marschnerLobb(), RealDataGLTest.engine()};
        int[] payloads = {14, 30};
        double worstRmse = 0;
        int worstMax = 0;
        for (int i = 0; i < volumes.length; i++) {
            Volume v = volumes[i];
            ReferenceRenderer reference = new ReferenceRenderer(v);
            List<BufferedImage> whole = render(v, cases(), null);
            List<BufferedImage> bricked = render(v, cases(), new BrickedVolume(v, payloads[i], 1L << 30));
            for (int c = 0; c < NAMES.length; c++) {
                RenderSettings s = cases().get(c);
                String label = v + ", P " + payloads[i] + ", " + NAMES[c];
                ImageDifference d = ImageDifference.of(bricked.get(c), whole.get(c));
                boolean[] ill = IllConditionedRays.mask(v, s);
                ImageDifference r =
                        ImageDifference.of(bricked.get(c), reference.render(s).toImage(), ill);
                System.out.println(label + ": against one texture " + d + ", against the reference " + r);
                assertTrue(d.rmse() <= 0.05 && d.max() <= 1, label + " against one texture: " + d);
                assertTrue(r.rmse() <= 0.5 && r.max() <= 3, label + " against the reference: " + r);
                worstRmse = Math.max(worstRmse, d.rmse());
                worstMax = Math.max(worstMax, d.max());
            }
        }
        System.out.printf("bricked against one texture, worst: RMSE %.4f/255, max %d/255%n", worstRmse, worstMax);
    }

    /**
     * With only the coarsest level resident the image is the one-texture image of that level's grid: even sizes, so
     * its box is the same, a step of a quarter of the voxels there (level 2), so the samples are the same, and the
     * full grid's value range (MIP and AIP, whose values do not depend on the reference step). Tolerance: RMSE
     * 0.2/255 over all pixels, and max 1/255 over the rays that cross the box ({@link #grazingOnTheCoarseGrid}).
     */
    @Test
    void theCoarseLevelAloneRendersThatLevel() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb(48);
        VolumeBrickSource levels = new VolumeBrickSource(v, 14, v.toString());
        BrickedVolume bricks = new BrickedVolume(v, levels, 14, 1L << 30);
        int coarsest = bricks.layout().levelCount() - 1;
        Volume coarse = levels.level(coarsest);
        assertEquals(12, coarse.nx(), "48 → 24 → 12");
        List<RenderSettings> fine = List.of(
                RenderSettings.builder(SIZE, SIZE).mode(CompositingMode.MIP).build(),
                RenderSettings.builder(SIZE, SIZE).mode(CompositingMode.AIP).build());
        List<RenderSettings> same = new ArrayList<>();
        for (RenderSettings s : fine) {
            same.add(s.toBuilder()
                    .step(s.step() / 4)
                    .valueRange(ValueRange.of(v))
                    .build());
        }
        List<BufferedImage> atCoarsest = GLTestContext.get().call(gl -> {
            try {
                bricks.upload(gl, coarsest);
                return frames(gl, bricks, fine);
            } finally {
                bricks.dispose(gl);
            }
        });
        List<BufferedImage> ofCoarse = render(coarse, same, null);
        List<BufferedImage> ofFine = render(v, fine, null);
        for (int c = 0; c < fine.size(); c++) {
            boolean[] grazing = grazingOnTheCoarseGrid(coarse, fine.get(c));
            ImageDifference d = ImageDifference.of(atCoarsest.get(c), ofCoarse.get(c), grazing);
            ImageDifference f = ImageDifference.of(atCoarsest.get(c), ofFine.get(c));
            String label = fine.get(c).mode().cliName();

            System.out.println("coarsest level only, " + label + ": against its grid " + d + " (max over the "
                    + (grazing.length - IllConditionedRays.count(grazing))
                    + " rays that cross the box), against level 0 "
                    + f);
            assertTrue(
                    ImageDifference.of(atCoarsest.get(c), ofCoarse.get(c)).rmse() <= 0.2 && d.max() <= 1,
                    label + " against the coarse grid: " + d);
            assertTrue(f.rmse() > 1, label + ": the coarse level shows");
        }
    }

    /**
     * Streaming: while the feed has nothing at hand (a cache still loading), or with a bias that asks for the
     * coarsest level everywhere, only the coarsest level is sampled and the image is that level's (as {@link
     * #theCoarseLevelAloneRendersThatLevel}); with a feed that has every brick, a few bricks a frame, the frames
     * converge to the full-resolution image (within the bricked tolerance of {@link #bricksRenderTheOneTextureImage}).
     */
    @Test
    void streamedBricksConvergeToTheExactImage() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb(48);
        VolumeBrickSource levels = new VolumeBrickSource(v, 14, v.toString());
        BrickedVolume bricks = new BrickedVolume(v, levels, 14, 1L << 30);
        int coarsest = bricks.layout().levelCount() - 1;
        RenderSettings mip =
                RenderSettings.builder(SIZE, SIZE).mode(CompositingMode.MIP).build();
        RenderSettings ftb = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        BufferedImage coarseMip = render(
                        levels.level(coarsest),
                        List.of(mip.toBuilder()
                                .step(mip.step() / 4)
                                .valueRange(ValueRange.of(v))
                                .build()),
                        null)
                .get(0);
        List<BufferedImage> exact = render(v, List.of(mip, ftb), null);
        long brickBytes = bricks.layout().slotTexels() * Float.BYTES;
        int[] frames = new int[1];
        List<BufferedImage> images = GLTestContext.get().call(gl -> {
            VolumeRenderer renderer = null;
            try {
                List<BufferedImage> out = new ArrayList<>();
                bricks.stream(gl, key -> null, 0, LevelOfDetail.FULL_DETAIL);
                renderer = new VolumeRenderer(gl, bricks);
                renderer.render(gl, mip);
                out.add(renderer.image(gl));
                assertEquals(bricks.layout().brickCount(0) + bricks.layout().brickCount(1), bricks.pending());
                bricks.stream(gl, new SynchronousBrickFeed(bricks.source(), bricks.layout()), 0, 100);
                renderer.render(gl, mip);
                out.add(renderer.image(gl));
                assertEquals(0, bricks.pending(), "the coarsest level is all a bias of 100 asks for");
                bricks.stream(gl, new SynchronousBrickFeed(bricks.source(), bricks.layout()), 8 * brickBytes, -1e300);
                do {
                    renderer.render(gl, mip);
                    frames[0]++;
                } while (bricks.pending() > 0 && frames[0] < 100);
                out.add(renderer.image(gl));
                renderer.render(gl, ftb);
                out.add(renderer.image(gl));
                return out;
            } finally {
                if (renderer != null) renderer.dispose(gl);
                bricks.dispose(gl);
            }
        });
        boolean[] grazing = grazingOnTheCoarseGrid(levels.level(coarsest), mip);
        for (int i = 0; i < 2; i++) {
            ImageDifference d = ImageDifference.of(images.get(i), coarseMip, grazing);
            System.out.println("streamed, coarsest only (" + (i == 0 ? "nothing at hand" : "bias 100") + "): " + d);
            assertTrue(d.max() <= 1, d.toString());
        }
        assertEquals(
                (bricks.layout().brickCount(0) + bricks.layout().brickCount(1) + 7) / 8,
                frames[0],
                "8 bricks a frame: " + frames[0] + " frames");
        for (int i = 0; i < 2; i++) {
            ImageDifference d = ImageDifference.of(images.get(2 + i), exact.get(i));
            System.out.println("streamed, after " + frames[0] + " frames, " + (i == 0 ? "mip" : "ftb") + ": " + d);
            assertTrue(d.rmse() <= 0.05 && d.max() <= 1, d.toString());
        }
    }

    /**
     * Empty-space skipping on a coarse level reads the occupancy of the full grid with the level's reach added to the
     * blocks' margins ({@link SampledVolume#readReach}), so it leaps only where the coarse samples are clear too: on and
     * off give the same image bit for bit, and it still leaps.
     */
    @Test
    void skippingOnACoarseLevelChangesNothing() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb(48);
        BrickedVolume bricks = new BrickedVolume(v, 14, 1L << 30);
        RenderSettings on = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(SkippingGLTest.narrowBand())
                .build();
        RenderSettings off = on.toBuilder().skipEmptySpace(false).build();
        int levels = bricks.layout().levelCount();
        List<BufferedImage> images = new ArrayList<>();
        List<RayStatistics> counts = new ArrayList<>();
        GLTestContext.get().call(gl -> {
            VolumeRenderer renderer = null;
            try {
                // one renderer while the level changes under it, as a viewer's would: the occupancy follows
                for (int level = 0; level < levels; level++) {
                    bricks.upload(gl, level);
                    if (renderer == null) renderer = new VolumeRenderer(gl, bricks);
                    for (RenderSettings s : List.of(on, off)) {
                        counts.add(renderer.countedFrame(gl, s));
                        images.add(renderer.image(gl));
                    }
                }
                return null;
            } finally {
                if (renderer != null) renderer.dispose(gl);
                bricks.dispose(gl);
            }
        });
        for (int l = 0; l < levels; l++) {
            ImageDifference d = ImageDifference.of(images.get(2 * l), images.get(2 * l + 1));
            long leaping = counts.get(2 * l).samples(),
                    walking = counts.get(2 * l + 1).samples();
            System.out.println(
                    "level " + l + ", skipping on against off: " + d + ", samples " + leaping + " against " + walking);
            assertEquals(0, d.max(), "level " + l + ": " + d);
            assertTrue(leaping < walking, "level " + l + ": skipping leaps");
        }
    }

    /**
     * The rays the two renders need not agree on: those that in float64 miss the box or only graze it on the coarse
     * grid, whose grazing length (δ/1000) is four times the full grid's: where float32's slab test finds a short
     * segment on such a ray, the full grid's render samples it and the coarse grid's shows the background.
     */
    private static boolean[] grazingOnTheCoarseGrid(Volume coarse, RenderSettings s) {
        VolumeBox box = VolumeBox.of(coarse);
        boolean[] mask = new boolean[s.width() * s.height()];
        for (int py = 0; py < s.height(); py++) {
            for (int px = 0; px < s.width(); px++) {
                mask[py * s.width() + px] = box.clip(s.camera().ray(px, py, s.width(), s.height()), s.clipping())
                        .map(seg -> seg.tOut() - seg.tIn() <= box.grazingLength())
                        .orElse(true);
            }
        }
        return mask;
    }

    /** Renders {@code cases} with bricks, or with one texture where {@code bricks} is null. */
    static List<BufferedImage> render(Volume v, List<RenderSettings> cases, BrickedVolume bricks) throws Exception {
        return GLTestContext.get().call(gl -> {
            SampledVolume sampled = bricks != null ? bricks : new VolumeTexture(v);
            try {
                if (bricks != null) {
                    bricks.upload(gl, 0);
                } else {
                    ((VolumeTexture) sampled).upload(gl);
                }
                return frames(gl, sampled, cases);
            } finally {
                sampled.dispose(gl);
            }
        });
    }

    private static List<BufferedImage> frames(GL3ES3 gl, SampledVolume sampled, List<RenderSettings> cases) {
        VolumeRenderer renderer = new VolumeRenderer(gl, sampled);
        try {
            List<BufferedImage> out = new ArrayList<>();
            for (RenderSettings s : cases) {
                renderer.render(gl, s);
                out.add(renderer.image(gl));
            }
            return out;
        } finally {
            renderer.dispose(gl);
        }
    }
}
