package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GL3ES3;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLObjectCounter;
import tiger.core.GLTestContext;
import tiger.render.FrameAccount;
import tiger.render.ReferenceRenderer;
import tiger.render.RenderSettings;
import tiger.render.TestTransferFunctions;
import tiger.render.VolumeRenderer;
import tiger.render.VolumeTexture;
import tiger.tf.TransferFunctionImage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * Long runs without leaks: 10 000 frames with a transfer-function edit in every one, and 1 000 renderers made,
 * rendered and disposed, with the live GL objects counted ({@link GLObjectCounter}), the Java heap measured after
 * garbage collection and the process's resident memory (which holds the driver's allocations) read from /proc.
 * Both take seconds on llvmpipe; soaks ten times as long are tagged {@code long} ({@code ./tiger long-tests}).
 */
@Tag("gl")
class LoadAndFaultsGLTest {
    private static final Volume ML = SyntheticVolumes.marschnerLobb(17);
    private static final RenderSettings SMALL = RenderSettings.builder(16, 16)
            .transferFunction1D(TestTransferFunctions.ramp1D())
            .build();
    /** Footprints taken over a run: the first after a tenth of it, the rest spread over the remainder. */
    private static final int FOOTPRINTS = 10;

    @Test
    void tenThousandFramesWithATransferFunctionEditEach() throws Exception {
        framesWithEdits(10_000);
    }

    @Test
    @Tag("long")
    void aHundredThousandFramesWithATransferFunctionEditEach() throws Exception {
        framesWithEdits(100_000);
    }

    @Test
    void aThousandRenderersMadeAndDisposed() throws Exception {
        renderersMadeAndDisposed(1_000);
    }

    @Test
    @Tag("long")
    void tenThousandRenderersMadeAndDisposed() throws Exception {
        renderersMadeAndDisposed(10_000);
    }

    private static void framesWithEdits(int frames) throws Exception {
        GLTestContext.get().run(gl -> {
            int objects = GLObjectCounter.of(gl).total();
            VolumeTexture texture = new VolumeTexture(ML);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                List<Footprint> footprints = new ArrayList<>();
                RenderSettings s = SMALL;
                long start = System.nanoTime();
                for (int f = 0; f < frames; f++) {
                    s = SMALL.toBuilder().transferFunction1D(edited(f)).build();
                    FrameAccount account = renderer.render(gl, s);
                    assertEquals(1, account.tfUploads(), "frame " + f + " uploads its TF");
                    assertTrue(account.passesRun() >= 1, "frame " + f + " renders");
                    if (f >= frames / 10 && f % (frames / FOOTPRINTS) == 0) footprints.add(Footprint.measure(gl));
                }
                renderer.image(gl); // waits for the last frame
                System.out.printf(
                        "%d frames with a TF edit each, %.2f ms a frame; %s%n",
                        frames, (System.nanoTime() - start) / 1e6 / frames, Footprint.assertFlat(footprints, gl));
                RenderComparison.of(
                                "the last frame, after all the edits",
                                renderer.image(gl),
                                renderer.rgb(gl),
                                new ReferenceRenderer(ML).render(s))
                        .assertMatches();
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
            assertEquals(objects, GLObjectCounter.of(gl).total(), "every GL object freed");
            return null;
        });
    }

    /** The ramp TF with its opacity scaled anew in every frame: the same size, so each upload replaces texels. */
    private static TransferFunctionImage edited(int frame) {
        float[] t = TestTransferFunctions.ramp1D().texels();
        float scale = 0.5f + 0.5f * (frame % 97) / 96;
        for (int i = 3; i < t.length; i += 4) t[i] *= scale;
        return TransferFunctionImage.fromRgba(t.length / 4, 1, t);
    }

    private static void renderersMadeAndDisposed(int cycles) throws Exception {
        GLTestContext.get().run(gl -> {
            int objects = GLObjectCounter.of(gl).total();
            List<Footprint> footprints = new ArrayList<>();
            long start = System.nanoTime();
            for (int c = 0; c < cycles; c++) {
                VolumeTexture texture = new VolumeTexture(ML);
                texture.upload(gl);
                VolumeRenderer renderer = new VolumeRenderer(gl, texture);
                renderer.render(gl, SMALL);
                renderer.image(gl);
                renderer.dispose(gl);
                texture.dispose(gl);
                assertEquals(objects, GLObjectCounter.of(gl).total(), "cycle " + c + " left " + GLObjectCounter.of(gl));
                if (c >= cycles / 10 && c % (cycles / FOOTPRINTS) == 0) footprints.add(Footprint.measure(gl));
            }
            System.out.printf(
                    "%d renderers made, rendered and disposed, %.1f ms each; %s%n",
                    cycles, (System.nanoTime() - start) / 1e6 / cycles, Footprint.assertFlat(footprints, gl));
            return null;
        });
    }

    /** Live GL objects, Java heap in use after collection, and resident memory, at one moment. */
    private record Footprint(int glObjects, long heapBytes, long residentBytes) {
        /**
         * Growth allowed over a run, from its first footprint to the least of its last three: 16 MiB of heap (a leak
         * of 2 KiB a frame or a renderer would exceed it over 9 000 of them; collection leaves a few MiB of noise)
         * and 64 MiB resident (llvmpipe's JIT and malloc swing resident memory by tens of MiB and give it back
         * later, so a single reading proves nothing, while a leak raises the floor; a renderer's objects and
         * compiled shaders are well over 64 KiB, so 1 000 leaked ones would pass 64 MiB).
         */
        static final long HEAP_SLACK = 16L << 20, RESIDENT_SLACK = 64L << 20;

        static Footprint measure(GL3ES3 gl) {
            gl.glFinish();
            for (int i = 0; i < 3; i++) System.gc();
            return new Footprint(
                    GLObjectCounter.of(gl).total(),
                    ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed(),
                    readResident());
        }

        /** The resident set size from /proc/self/statm (pages of 4 KiB), or 0 where there is none. */
        private static long readResident() {
            try {
                return Long.parseLong(Files.readString(Path.of("/proc/self/statm"))
                                .trim()
                                .split("\\s+")[1])
                        * 4096;
            } catch (IOException e) {
                return 0;
            }
        }

        /** Asserts that the run's footprints stay flat after the first; returns what they measured. */
        static String assertFlat(List<Footprint> footprints, GL3ES3 gl) {
            Footprint first = footprints.get(0);
            List<Footprint> tail = footprints.subList(footprints.size() - 3, footprints.size());
            long heap = tail.stream().mapToLong(Footprint::heapBytes).min().orElseThrow() - first.heapBytes;
            long resident =
                    tail.stream().mapToLong(Footprint::residentBytes).min().orElseThrow() - first.residentBytes;
            long peak = footprints.stream()
                            .mapToLong(Footprint::residentBytes)
                            .max()
                            .orElseThrow()
                    - first.residentBytes;
            String measured = String.format(
                    "after the first tenth: GL objects %+d, heap %+.1f MiB, resident " + "%+.1f MiB (peak %+.1f MiB)",
                    GLObjectCounter.of(gl).total() - first.glObjects,
                    heap / 1048576.0,
                    resident / 1048576.0,
                    peak / 1048576.0);
            for (Footprint f : footprints) assertEquals(first.glObjects, f.glObjects, "live GL objects: " + measured);
            assertTrue(heap < HEAP_SLACK, "heap grew: " + measured);
            assertTrue(resident < RESIDENT_SLACK, "resident memory grew: " + measured);
            return measured;
        }
    }
}
