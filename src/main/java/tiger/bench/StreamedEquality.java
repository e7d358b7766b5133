package tiger.bench;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;
import tiger.render.BrickedVolume;
import tiger.render.ImageDifference;
import tiger.render.OutOfCoreStore;
import tiger.render.ReferenceRenderer;
import tiger.render.RenderSettings;
import tiger.render.VolumeRenderer;
import tiger.volume.Volume;
import tiger.volume.brick.CachedBrickFeed;
import tiger.volume.zarr.HttpStore;
import tiger.volume.zarr.OmeZarrWriter;

/**
 * A volume that fits in core, written as an OME-Zarr pyramid, served over HTTP and streamed out of core (from the
 * store's bricks and metadata alone, level 0 everywhere), against the same volume as one texture: the resting
 * images compared with each other and with the float64 reference, and both renderers' frame times measured
 * interleaved along an orbit.
 */
final class StreamedEquality {
    private static final long HOST_BUDGET = 256L << 20;
    private static final long WAIT_NS = 60_000_000_000L;

    /**
     * What the comparison found.
     *
     * @param streamedVsInCore the streamed resting image against the one-texture image
     * @param streamedVsReference against the float64 reference
     * @param inCoreVsReference the one-texture image against the reference, for scale
     * @param frames the frame times of the two arms, in core first
     * @param settleFrames the frames until no brick was pending
     */
    record Result(
            ImageDifference streamedVsInCore,
            ImageDifference streamedVsReference,
            ImageDifference inCoreVsReference,
            List<Measurement> frames,
            int settleFrames) {}

    private StreamedEquality() {}

    /** Compares {@code volume} streamed from a store in a temporary folder against it in core, at {@code s}. */
    static Result measure(BenchRun run, Volume volume, RenderSettings s) throws Exception {
        Path dir = Files.createTempDirectory("tiger-large-equality");
        try {
            Path folder = dir.resolve("store.ome.zarr");
            OmeZarrWriter.write(volume, folder);
            try (StoreServer server = new StoreServer(folder, 2)) {
                OutOfCoreStore store = OutOfCoreStore.open(
                        new HttpStore(server.uri(), HttpStore.Limits.defaults()),
                        null,
                        HOST_BUDGET,
                        BrickedVolume.DEFAULT_GPU_BUDGET_BYTES);
                BrickedVolume bricks = store.bricks();
                Rendered r;
                try (CachedBrickFeed feed = store.feed(bricks)) {
                    r = run.onGl(gl -> render(gl, run, volume, bricks, feed, s));
                }
                BufferedImage exact = new ReferenceRenderer(volume).render(s).toImage();
                return new Result(
                        ImageDifference.of(r.streamed(), r.inCore()),
                        ImageDifference.of(r.streamed(), exact),
                        ImageDifference.of(r.inCore(), exact),
                        r.frames(),
                        r.settleFrames());
            }
        } finally {
            try (Stream<Path> files = Files.walk(dir)) {
                for (Path p : files.sorted(Comparator.reverseOrder()).toList()) Files.delete(p);
            }
        }
    }

    /** The two resting images, the frame times and the frames to settle. */
    private record Rendered(BufferedImage streamed, BufferedImage inCore, List<Measurement> frames, int settleFrames) {}

    /** Streams {@code bricks} until none is pending at {@code s}, then times both renderers; GL thread. */
    private static Rendered render(
            GL3ES3 gl, BenchRun run, Volume volume, BrickedVolume bricks, CachedBrickFeed feed, RenderSettings s)
            throws InterruptedException {
        GpuScene inCore = null;
        VolumeRenderer streamed = null;
        try {
            bricks.stream(gl, feed, OutOfCoreStore.FRAME_BYTES, Double.NEGATIVE_INFINITY);
            streamed = new VolumeRenderer(gl, bricks);
            long deadline = System.nanoTime() + WAIT_NS;
            int frames = 0;
            do {
                streamed.render(gl, s);
                frames++;
                if (bricks.pending() > 0) Thread.sleep(2);
            } while (bricks.pending() > 0 && System.nanoTime() < deadline);
            if (bricks.pending() > 0) {
                throw new IllegalStateException(bricks.pending() + " bricks of " + volume + " still missing after "
                        + WAIT_NS / 1_000_000_000L + " s");
            }
            BufferedImage streamedImage = streamed.image(gl);
            inCore = GpuScene.upload(gl, volume, false);
            inCore.renderer().render(gl, s);
            BufferedImage inCoreImage = inCore.renderer().image(gl);
            List<Measurement> times = run.sampler()
                    .measure(
                            gl,
                            run.orbit(),
                            List.of(
                                    new Arm("in core, one texture", inCore.renderer(), s),
                                    new Arm("streamed bricks", streamed, s)));
            return new Rendered(streamedImage, inCoreImage, times, frames);
        } finally {
            if (inCore != null) inCore.dispose(gl);
            if (streamed != null) streamed.dispose(gl);
            bricks.dispose(gl);
        }
    }
}
