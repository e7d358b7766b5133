package tiger.render;

import tiger.core.GLInfo;
import tiger.core.OffscreenContext;
import tiger.volume.GradientVolume;
import tiger.volume.Volume;

import java.awt.image.BufferedImage;

/**
 * A volume on the GPU with no window: an {@link OffscreenContext} with the volume uploaded and a
 * {@link VolumeRenderer} for it, for command-line tools, benchmarks and examples. Every call runs on the context's
 * GL thread and waits for it. Close it to free the GL objects and the context.
 */
public final class HeadlessRenderer implements AutoCloseable {
    private final OffscreenContext context;
    private final VolumeTexture texture;
    private final VolumeRenderer renderer;

    private HeadlessRenderer(OffscreenContext context, VolumeTexture texture, VolumeRenderer renderer) {
        this.context = context;
        this.texture = texture;
        this.renderer = renderer;
    }

    /** Uploads {@code volume} (8-bit data as R8 when {@code eightBitAsR8}) into a new offscreen context. */
    public static HeadlessRenderer open(Volume volume, boolean eightBitAsR8) throws Exception {
        OffscreenContext context = OffscreenContext.create();
        try {
            return context.call(gl -> {
                VolumeTexture texture = new VolumeTexture(volume, eightBitAsR8);
                try {
                    texture.upload(gl);
                    return new HeadlessRenderer(context, texture, new VolumeRenderer(gl, texture));
                } catch (RuntimeException e) {
                    texture.dispose(gl);
                    throw e;
                }
            });
        } catch (Exception e) {
            context.close();
            throw e;
        }
    }

    public static HeadlessRenderer open(Volume volume) throws Exception { return open(volume, false); }

    public GLInfo info() { return context.info(); }

    /** Uploads precomputed gradients for {@link GradientSource#PRECOMPUTED}. */
    public void setGradients(GradientVolume g) throws Exception { context.run(gl -> { renderer.setGradients(gl, g); return null; }); }

    /** Renders a frame (passes with unchanged inputs are skipped) and returns its account. */
    public FrameAccount render(RenderSettings s) throws Exception { return context.call(gl -> renderer.render(gl, s)); }

    /** Renders {@code s} and returns the contract's 8-bit image. */
    public BufferedImage image(RenderSettings s) throws Exception {
        return context.call(gl -> {
            renderer.render(gl, s);
            return renderer.image(gl);
        });
    }

    /** The last frame's samples and empty-space leaps. */
    public RayStatistics statistics() throws Exception { return context.call(renderer::statistics); }

    /**
     * Times {@code frames} frames of {@code s} after one warm-up frame, each with every pass forced to run and
     * {@code glFinish} before the clock stops.
     * @return milliseconds per frame
     */
    public double[] time(RenderSettings s, int frames) throws Exception {
        return context.call(gl -> {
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

    @Override
    public void close() throws Exception {
        try {
            context.run(gl -> {
                renderer.dispose(gl);
                texture.dispose(gl);
                return null;
            });
        } finally {
            context.close();
        }
    }
}
