package tiger.render;

import java.awt.image.BufferedImage;
import java.lang.ref.Cleaner;
import java.util.logging.Level;
import java.util.logging.Logger;
import tiger.core.GLInfo;
import tiger.core.OffscreenContext;
import tiger.volume.GradientVolume;
import tiger.volume.Volume;
import tiger.volume.brick.BrickFeed;

/**
 * A volume on the GPU with no window: an {@link OffscreenContext} with the volume uploaded and a
 * {@link VolumeRenderer} for it, for services, command-line tools, benchmarks and tests. Every call runs on the
 * context's GL thread and waits for it, so any thread may call, one at a time or concurrently.
 * <p>
 * Close it (try-with-resources) to free the GL objects and the context; closing twice does nothing, and any other
 * call after it throws {@link IllegalStateException}. A renderer that becomes unreachable unclosed is freed by a
 * {@link Cleaner}, which logs a warning that it had to: the GL objects are deleted on the GL thread, then the
 * context is destroyed.
 */
public final class HeadlessRenderer implements AutoCloseable {
    private static final Logger LOG = Logger.getLogger(HeadlessRenderer.class.getName());
    private static final Cleaner CLEANER = Cleaner.create();

    private final Resources resources;
    private final Cleaner.Cleanable cleanable;

    /** What a renderer holds, freed once; it must not refer to the renderer, or the cleaner would never run. */
    private static final class Resources implements Runnable {
        private final OffscreenContext context;
        private final VolumeRenderer renderer;
        private final boolean eightBitAsR8;
        private final long gpuBudget;
        private SampledVolume texture; // GL thread only
        private BrickedVolume streamed; // the texture while it streams, else null; GL thread only
        private volatile boolean closed;

        Resources(
                OffscreenContext context,
                SampledVolume texture,
                VolumeRenderer renderer,
                boolean eightBitAsR8,
                long gpuBudget) {
            this.context = context;
            this.texture = texture;
            this.renderer = renderer;
            this.eightBitAsR8 = eightBitAsR8;
            this.gpuBudget = gpuBudget;
        }

        @Override
        public void run() {
            if (!closed) LOG.warning("a HeadlessRenderer was not closed; the cleaner freed its GL objects and context");
            try {
                context.run(gl -> {
                    renderer.dispose(gl);
                    texture.dispose(gl);
                    return null;
                });
            } catch (RuntimeException e) {
                LOG.log(Level.WARNING, "freeing a HeadlessRenderer's GL objects failed", e);
            } finally {
                context.close();
            }
        }
    }

    private HeadlessRenderer(Resources resources) {
        this.resources = resources;
        cleanable = CLEANER.register(this, resources);
    }

    /**
     * Uploads {@code volume} (8-bit data as R8 when {@code eightBitAsR8}) into a new offscreen context: as one
     * texture, or as bricks when it exceeds {@code GL_MAX_3D_TEXTURE_SIZE} on an axis or {@code gpuBudget}
     * ({@link VolumeUpload}).
     * @param volume the volume to render
     * @param eightBitAsR8 whether 8-bit data is uploaded as R8 instead of the default format
     * @param gpuBudget the GPU memory the volume may take, in bytes
     * @return the renderer; close it to free the context
     * @throws tiger.core.GLContextException when no GL context can be made
     * @throws IllegalArgumentException when not even the volume's coarsest level of bricks fits {@code gpuBudget}
     */
    public static HeadlessRenderer open(Volume volume, boolean eightBitAsR8, long gpuBudget) {
        OffscreenContext context = OffscreenContext.create();
        try {
            return context.call(gl -> {
                SampledVolume texture = VolumeUpload.upload(gl, volume, eightBitAsR8, gpuBudget);
                return new HeadlessRenderer(
                        new Resources(context, texture, new VolumeRenderer(gl, texture), eightBitAsR8, gpuBudget));
            });
        } catch (RuntimeException | Error e) {
            context.close();
            throw e;
        }
    }

    /**
     * Streams {@code bricks} into a new offscreen context ({@link BrickedVolume#stream}, level 0 wherever a view
     * needs it): the coarsest level now, before each frame the bricks its view needs that {@code feed} has at hand;
     * {@link #settle} renders until none is missing. A later {@link #setVolume} uploads within the default GPU budget.
     * @param bricks the bricks, not uploaded yet; the renderer frees them
     * @param feed where brick data comes from, never blocking; the caller closes it after the renderer
     * @param frameBytes the bytes of brick data one frame may upload
     * @return the renderer; close it to free the context
     * @throws tiger.core.GLContextException when no GL context can be made
     * @throws IllegalArgumentException when the GPU budget of {@code bricks} cannot hold their coarsest level
     */
    public static HeadlessRenderer stream(BrickedVolume bricks, BrickFeed feed, long frameBytes) {
        return stream(bricks, feed, frameBytes, LevelOfDetail.FULL_DETAIL);
    }

    /**
     * Streams {@code bricks} as {@link #stream(BrickedVolume, BrickFeed, long)} does, each sample at the level its
     * footprint picks with {@code bias} ({@link BrickedVolume#stream}): the one-shot image of a view that streams so.
     * @param bricks the bricks, not uploaded yet; the renderer frees them
     * @param feed where brick data comes from, never blocking; the caller closes it after the renderer
     * @param frameBytes the bytes of brick data one frame may upload
     * @param bias the level-of-detail bias; negative infinity keeps level 0 everywhere
     * @return the renderer; close it to free the context
     * @throws tiger.core.GLContextException when no GL context can be made
     * @throws IllegalArgumentException when the GPU budget of {@code bricks} cannot hold their coarsest level
     */
    public static HeadlessRenderer stream(BrickedVolume bricks, BrickFeed feed, long frameBytes, double bias) {
        OffscreenContext context = OffscreenContext.create();
        try {
            return context.call(gl -> {
                try {
                    bricks.stream(gl, feed, frameBytes, bias);
                    Resources r = new Resources(
                            context,
                            bricks,
                            new VolumeRenderer(gl, bricks),
                            false,
                            BrickedVolume.DEFAULT_GPU_BUDGET_BYTES);
                    r.streamed = bricks;
                    return new HeadlessRenderer(r);
                } catch (RuntimeException e) {
                    bricks.dispose(gl);
                    throw e;
                }
            });
        } catch (RuntimeException | Error e) {
            context.close();
            throw e;
        }
    }

    /**
     * Renders {@code s} until no brick its view needs is missing, at most {@code maxFrames} frames and about {@code
     * timeoutNanos}, pausing 2 ms between frames for the feed's loaders.
     * @param s the settings
     * @param maxFrames the most frames to render, at least 1
     * @param timeoutNanos how long to keep rendering
     * @return the frames rendered, the bricks still missing after the last (0 when it settled) and those resident
     * @throws IllegalStateException when the renderer was not made by {@link #stream}
     */
    public Settling settle(RenderSettings s, int maxFrames, long timeoutNanos) {
        return resources.context.call(gl -> {
            BrickedVolume bricks = resources.streamed;
            if (bricks == null) throw new IllegalStateException("only a streamed volume settles");
            long deadline = System.nanoTime() + timeoutNanos;
            int frames = 0;
            while (true) {
                resources.renderer.render(gl, s);
                frames++;
                if (bricks.pending() == 0 || frames >= maxFrames || System.nanoTime() >= deadline) {
                    return new Settling(
                            frames,
                            bricks.pending(),
                            bricks.residentCount(),
                            bricks.layout().pyramidBricks());
                }
                Thread.sleep(2);
            }
        });
    }

    /**
     * How {@link #settle} ended.
     * @param frames the frames rendered
     * @param pending the bricks the last frame needed and did not have: 0 once nothing more will arrive
     * @param resident the bricks resident on the GPU
     * @param total the bricks of every level; fewer resident means the GPU budget held only part of the pyramid and
     *     samples fell back to coarser levels where finer bricks did not fit
     */
    public record Settling(int frames, int pending, int resident, long total) {}

    /**
     * Uploads {@code volume} (8-bit data as R8 when {@code eightBitAsR8}) into a new offscreen context, within the
     * default GPU budget ({@link BrickedVolume#DEFAULT_GPU_BUDGET_BYTES}).
     * @param volume the volume to render
     * @param eightBitAsR8 whether 8-bit data is uploaded as R8 instead of the default format
     * @return the renderer; close it to free the context
     * @throws tiger.core.GLContextException when no GL context can be made
     */
    public static HeadlessRenderer open(Volume volume, boolean eightBitAsR8) {
        return open(volume, eightBitAsR8, BrickedVolume.DEFAULT_GPU_BUDGET_BYTES);
    }

    /**
     * Uploads {@code volume} in its default format into a new offscreen context, within the default GPU budget.
     * @param volume the volume to render
     * @return the renderer; close it to free the context
     * @throws tiger.core.GLContextException when no GL context can be made
     */
    public static HeadlessRenderer open(Volume volume) {
        return open(volume, false);
    }

    /** {@return the level of bricks rendered when the volume went as bricks ({@link VolumeUpload}), else empty} */
    public java.util.OptionalInt brickLevel() {
        return resources.context.call(gl -> resources.texture.bricked()
                ? java.util.OptionalInt.of(resources.texture.level())
                : java.util.OptionalInt.empty());
    }

    /** {@return the route, version and renderer of the context} */
    public GLInfo info() {
        return resources.context.info();
    }

    /**
     * Renders {@code volume} from now on in the same context: uploads it, then frees the previous volume's textures
     * (and its precomputed gradients). The next frame is the one a new renderer of {@code volume} would make.
     * @param volume the volume to render from now on
     */
    public void setVolume(Volume volume) {
        resources.context.run(gl -> {
            SampledVolume texture = VolumeUpload.upload(gl, volume, resources.eightBitAsR8, resources.gpuBudget);
            resources.renderer.setVolume(gl, texture);
            resources.texture.dispose(gl);
            resources.texture = texture;
            resources.streamed = null;
            return null;
        });
    }

    /**
     * Uploads precomputed gradients for {@link GradientSource#PRECOMPUTED}.
     * @param g the gradients of the current volume
     */
    public void setGradients(GradientVolume g) {
        resources.context.run(gl -> {
            resources.renderer.setGradients(gl, g);
            return null;
        });
    }

    /**
     * Renders a frame (passes with unchanged inputs are skipped) and returns its account.
     * @param s the settings
     * @return what the frame ran and skipped
     */
    public FrameAccount render(RenderSettings s) {
        return resources.context.call(gl -> resources.renderer.render(gl, s));
    }

    /**
     * Renders {@code s} and returns the contract's 8-bit RGB image.
     * @param s the settings
     * @return the image, {@code s}'s size
     */
    public BufferedImage image(RenderSettings s) {
        return resources.context.call(gl -> {
            resources.renderer.render(gl, s);
            return resources.renderer.image(gl);
        });
    }

    /**
     * Renders {@code s} and returns the image with the composite's opacity as alpha
     * ({@link VolumeRenderer#imageWithAlpha}).
     * @param s the settings
     * @return the premultiplied ARGB image
     */
    public BufferedImage imageWithAlpha(RenderSettings s) {
        return resources.context.call(gl -> {
            resources.renderer.render(gl, s);
            return resources.renderer.imageWithAlpha(gl);
        });
    }

    /**
     * Renders {@code s} once with its rays counted ({@link VolumeRenderer#countedFrame}).
     * @param s the settings
     * @return the frame's samples and empty-space leaps
     */
    public RayStatistics statistics(RenderSettings s) {
        return resources.context.call(gl -> resources.renderer.countedFrame(gl, s));
    }

    /**
     * Times {@code frames} frames of {@code s} after one warm-up frame, each with every pass forced to run and
     * {@code glFinish} before the clock stops.
     * @param s the settings
     * @param frames how many frames to time
     * @return milliseconds per frame
     */
    public double[] time(RenderSettings s, int frames) {
        VolumeRenderer renderer = resources.renderer;
        return resources.context.call(gl -> {
            renderer.render(gl, s);
            gl.glFinish();
            double[] ms = new double[frames];
            for (int f = 0; f < frames; f++) {
                renderer.invalidate();
                long t0 = System.nanoTime();
                renderer.render(gl, s);
                gl.glFinish();
                ms[f] = (System.nanoTime() - t0) / 1e6;
            }
            return ms;
        });
    }

    /** Frees the GL objects and destroys the context; a second call does nothing. */
    @Override
    public void close() {
        resources.closed = true;
        cleanable.clean();
    }
}
