package tiger.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.logging.Handler;
import java.util.logging.Level;
import java.util.logging.LogRecord;
import java.util.logging.Logger;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLObjectCounter;
import tiger.core.GLTestContext;
import tiger.core.OffscreenContext;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/** Closing, collecting, swapping volumes and reading alpha: the public lifecycle of the rendering API. */
@Tag("gl")
class LifecycleGLTest {
    private static final int SIZE = 96;

    /** Disposing or closing a second time frees nothing twice: the live GL-object count returns to where it began. */
    @Test
    void everythingClosesTwice() {
        Volume v = SyntheticVolumes.marschnerLobb(17);
        GLTestContext.get().run(gl -> {
            GLObjectCounter counter = GLObjectCounter.of(gl);
            int before = counter.total();
            VolumeTexture texture = new VolumeTexture(v);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            renderer.render(
                    gl,
                    RenderSettings.builder(SIZE, SIZE)
                            .transferFunction1D(TestTransferFunctions.ramp1D())
                            .build());
            SliceEffect slice = new SliceEffect(gl, texture);
            slice.render(gl);
            for (int i = 0; i < 2; i++) {
                slice.dispose(gl);
                renderer.dispose(gl);
                texture.dispose(gl);
                assertEquals(before, counter.total(), "live GL objects after dispose #" + (i + 1) + ": " + counter);
            }
            return null;
        });
        OffscreenContext context = OffscreenContext.create();
        context.close();
        context.close();
        assertThrows(IllegalStateException.class, () -> context.run(gl -> null));
        HeadlessRenderer headless = HeadlessRenderer.open(v);
        headless.close();
        headless.close();
        assertThrows(IllegalStateException.class, () -> headless.render(mip()));
    }

    /**
     * A renderer dropped without close is freed by the cleaner, which says so in the log, and its GL thread ends.
     * The wait is bounded (60 s of System.gc rounds; it takes one or two on a quiet JVM).
     */
    @Test
    void aForgottenRendererIsFreedAndLogged() throws InterruptedException {
        List<LogRecord> warnings = new CopyOnWriteArrayList<>();
        Handler handler = new Handler() {
            @Override
            public void publish(LogRecord r) {
                if (r.getLevel() == Level.WARNING) warnings.add(r);
            }

            @Override
            public void flush() {}

            @Override
            public void close() {}
        };
        Logger log = Logger.getLogger(HeadlessRenderer.class.getName());
        log.addHandler(handler);
        try {
            GLTestContext.get(); // the shared context's thread, which stays
            int glThreads = glThreads();
            openAndForget();
            assertEquals(glThreads + 1, glThreads(), "the forgotten renderer's GL thread runs");
            long deadline = System.nanoTime() + 60_000_000_000L;
            while ((warnings.isEmpty() || glThreads() > glThreads) && System.nanoTime() < deadline) {
                System.gc();
                Thread.sleep(100);
            }
            assertEquals(1, warnings.size(), "warnings logged");
            assertTrue(
                    warnings.get(0).getMessage().contains("not closed"),
                    warnings.get(0).getMessage());
            assertEquals(glThreads, glThreads(), "GL threads once the cleaner ran");
        } finally {
            log.removeHandler(handler);
        }
    }

    private static void openAndForget() {
        HeadlessRenderer r = HeadlessRenderer.open(SyntheticVolumes.marschnerLobb(17));
        r.render(mip());
    }

    private static RenderSettings mip() {
        return RenderSettings.builder(SIZE, SIZE).mode(CompositingMode.MIP).build();
    }

    private static int glThreads() {
        return (int) Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.getName().equals("tiger-gl") && t.isAlive())
                .count();
    }

    /**
     * A renderer given a second volume of other dimensions and range renders it bit for bit as a new renderer of it
     * does (with empty-space skipping on a 1D TF and a 2D TF, whose occupancy grid and gmax belong to the volume), and
     * holds as many textures as that new renderer: the first volume's occupancy was freed. (Its compiled shader
     * variants stay cached, so it may hold more programs than the new renderer.)
     */
    @Test
    void aSwappedVolumeRendersLikeAFreshRenderer() {
        Volume first = SyntheticVolumes.marschnerLobb(), second = SyntheticVolumes.sphere(30, 0.4);
        RenderSettings[] frames = {
            RenderSettings.builder(SIZE, SIZE)
                    .transferFunction1D(TestTransferFunctions.ramp1D())
                    .build(),
            RenderSettings.builder(SIZE, SIZE)
                    .transferFunction2D(TestTransferFunctions.boundaries2D())
                    .build(),
        };
        GLTestContext.get().run(gl -> {
            GLObjectCounter counter = GLObjectCounter.of(gl);
            int before = counter.total(), texturesBefore = counter.live(GLObjectCounter.Kind.TEXTURE);
            VolumeTexture fresh = new VolumeTexture(second);
            fresh.upload(gl);
            VolumeRenderer freshRenderer = new VolumeRenderer(gl, fresh);
            int[][] expected = new int[frames.length][];
            for (int f = 0; f < frames.length; f++) {
                freshRenderer.render(gl, frames[f]);
                expected[f] = pixels(freshRenderer.image(gl));
            }
            int freshTextures = counter.live(GLObjectCounter.Kind.TEXTURE) - texturesBefore;
            freshRenderer.dispose(gl);
            fresh.dispose(gl);

            VolumeTexture old = new VolumeTexture(first);
            old.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, old);
            for (RenderSettings s : frames) renderer.render(gl, s);
            VolumeTexture swapped = new VolumeTexture(second);
            swapped.upload(gl);
            renderer.setVolume(gl, swapped);
            old.dispose(gl);
            for (int f = 0; f < frames.length; f++) {
                renderer.render(gl, frames[f]);
                assertArrayEquals(expected[f], pixels(renderer.image(gl)), "frame " + f + " after the swap");
            }
            assertEquals(
                    freshTextures,
                    counter.live(GLObjectCounter.Kind.TEXTURE) - texturesBefore,
                    "textures after the swap: " + counter);
            renderer.dispose(gl);
            swapped.dispose(gl);
            assertEquals(before, counter.total(), "GL objects at the end");
            return null;
        });
    }

    /**
     * The image with alpha has the reference's opacity, quantized like a colour channel, and the RGB image's colour.
     * Tolerance as for colour (VolumeRendererGLTest): RMSE ≤ 0.5/255, max ≤ 3/255 outside the ill-conditioned rays.
     */
    @Test
    void theImageWithAlphaCarriesTheCompositesOpacity() {
        Volume v = SyntheticVolumes.marschnerLobb();
        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        BufferedImage[] gpu = GLTestContext.get().call(gl -> {
            VolumeTexture texture = new VolumeTexture(v);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                renderer.render(gl, s);
                return new BufferedImage[] {renderer.imageWithAlpha(gl), renderer.image(gl)};
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
        });
        int[] argb = pixels(gpu[0]), rgb = pixels(gpu[1]);
        int partial = 0;
        for (int i = 0; i < argb.length; i++) {
            assertEquals(rgb[i], argb[i] & 0xFFFFFF, "colour of pixel " + i);
            int a = argb[i] >>> 24;
            if (a > 0 && a < 255) partial++;
        }
        assertTrue(partial > argb.length / 10, "pixels of partial opacity: " + partial);
        ImageDifference d = ImageDifference.of(
                alphaAsGrey(gpu[0]),
                alphaAsGrey(new ReferenceRenderer(v).render(s).toImageWithAlpha()),
                IllConditionedRays.mask(v, s));
        System.out.println("alpha against the reference: " + d + ", partially opaque pixels " + partial);
        assertTrue(d.rmse() <= 0.5 && d.max() <= 3, "alpha: " + d);
    }

    /** The pixels as stored (getRGB would undo a premultiplied image's alpha). */
    private static int[] pixels(BufferedImage image) {
        return (int[]) image.getRaster().getDataElements(0, 0, image.getWidth(), image.getHeight(), null);
    }

    private static BufferedImage alphaAsGrey(BufferedImage image) {
        int[] p = pixels(image);
        BufferedImage grey = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        for (int i = 0; i < p.length; i++) p[i] = (p[i] >>> 24) * 0x010101;
        grey.getRaster().setDataElements(0, 0, image.getWidth(), image.getHeight(), p);
        return grey;
    }
}
