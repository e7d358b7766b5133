package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.lang.management.BufferPoolMXBean;
import java.lang.management.ManagementFactory;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import java.util.concurrent.atomic.DoubleAccumulator;
import java.util.function.Supplier;
import java.util.stream.Stream;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.core.GLTestContext;
import tiger.render.ImageDifference;
import tiger.render.RenderSettings;
import tiger.render.TestTransferFunctions;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * Loads that stop half-way and loads beside rendering. A cancelled read, of one headerless file on the caller's
 * thread or of a slice series on a few reading threads, must keep nothing once it has returned: no open file, no
 * reading thread, no volume, and (after a collection) no direct memory. A read on a background thread must leave
 * the frames rendered meanwhile unchanged, and the volume it delivers must render like its reference.
 */
class VolumeLoadingStressTest {
    private static final int NX = 128, NY = 128, NZ = 64;
    private static final int TRIALS = 20;
    private static final Volume DATA = StressVolumes.filled(
                    VoxelType.UINT16, NX, NY, NZ, StressVolumes.random(13, 0, 65536, true))
            .build();

    @TempDir
    Path dir;

    /** {@link #DATA} in one headerless file, which {@link #rawLayout()} reads. */
    private Path rawFile() throws IOException {
        return Files.write(dir.resolve("volume.raw"), bytes(DATA));
    }

    private static ReadOptions.Builder rawLayout() {
        return ReadOptions.builder().raw(NX, NY, NZ, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 1, 1, 1);
    }

    /** {@link #DATA} as one file per slice, {@code slice.0} to {@code slice.63}, and the pattern that names them. */
    private Path sliceSeries() throws IOException {
        byte[] all = bytes(DATA);
        int slice = NX * NY * 2;
        for (int k = 0; k < NZ; k++) {
            Files.write(dir.resolve("slice." + k), Arrays.copyOfRange(all, k * slice, (k + 1) * slice));
        }
        return dir.resolve("slice.%d");
    }

    private static byte[] bytes(Volume v) {
        ByteBuffer data = v.data();
        byte[] b = new byte[data.remaining()];
        data.get(b);
        return b;
    }

    @Test
    void aReadOfOneFileCancelledHalfWayLeavesNothingBehind() throws Exception {
        cancelHalfWay("one raw file", rawFile(), VolumeLoadingStressTest::rawLayout);
    }

    @Test
    void aReadOfASliceSeriesCancelledHalfWayLeavesNothingBehind() throws Exception {
        cancelHalfWay("a slice series", sliceSeries(), () -> rawLayout().slices(0, NZ - 1));
    }

    /**
     * Reads {@code path} {@value #TRIALS} times with the options {@code options} makes (a fresh builder each time:
     * builders are mutable), cancelled once half of it is read, then once whole. A thread outliving its read holds
     * its file open for a moment only, so one read would catch it by luck; twenty catch it surely.
     */
    private void cancelHalfWay(String label, Path path, Supplier<ReadOptions.Builder> options) throws Exception {
        int threads = Thread.activeCount();
        long direct = directBytes();
        for (int trial = 0; trial < TRIALS; trial++) {
            DoubleAccumulator reached = new DoubleAccumulator(Math::max, 0);
            ReadOptions cancelled = options.get()
                    .progress((stage, f) -> reached.accumulate(f))
                    .cancelled(() -> reached.get() >= 0.5)
                    .build();
            assertThrows(CancellationException.class, () -> Volumes.read(path, cancelled), label);
            assertTrue(reached.get() >= 0.5 && reached.get() < 1, label + " stopped half-way, at " + reached.get());
            assertEquals(0, openFilesIn(dir), label + ", read " + trial + ": files open once the read returned");
        }
        // A thread ends just after its last task and a buffer is freed by a garbage collection, so both get 5 s.
        // The reads' buffers are DATA's 2 MiB each, so 1 MiB of slack tells one from the JVM's own small buffers.
        long end = System.currentTimeMillis() + 5000;
        while (Thread.activeCount() > threads || directBytes() > direct + (1 << 20)) {
            assertTrue(
                    System.currentTimeMillis() < end,
                    label + " kept " + (Thread.activeCount() - threads) + " threads and " + (directBytes() - direct)
                            + " bytes of direct memory");
            System.gc();
            Thread.sleep(50);
        }
        assertArrayEquals(bytes(DATA), bytes(Volumes.read(path, options.get().build())), label + " reads whole after");
    }

    /** The process's open files inside {@code folder}, from /proc/self/fd. */
    private static long openFilesIn(Path folder) throws IOException {
        long open = 0;
        try (Stream<Path> fds = Files.list(Path.of("/proc/self/fd"))) {
            for (Path fd : (Iterable<Path>) fds::iterator) {
                try {
                    if (Files.readSymbolicLink(fd).startsWith(folder)) open++;
                } catch (IOException closedMeanwhile) {
                    // a descriptor of some other part of the JVM, closed while the list was read
                }
            }
        }
        return open;
    }

    private static long directBytes() {
        return ManagementFactory.getPlatformMXBeans(BufferPoolMXBean.class).stream()
                .filter(p -> p.getName().equals("direct"))
                .mapToLong(BufferPoolMXBean::getMemoryUsed)
                .sum();
    }

    @Test
    @Tag("gl")
    void loadingOnABackgroundThreadWhileRendering() throws Exception {
        Path raw = rawFile();
        Volume shown = SyntheticVolumes.marschnerLobb(33);
        RenderSettings s = RenderSettings.builder(48, 48)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        AtomicReference<Thread> reader = new AtomicReference<>();
        AtomicInteger framesDone = new AtomicInteger();
        // a slow disk: each progress report of the reading thread waits for the GL thread to finish a frame (or 1 s),
        // so the read spans as many frames as it makes reports, however fast either side runs
        ReadOptions slow = rawLayout()
                .progress((stage, f) -> {
                    reader.set(Thread.currentThread());
                    int seen = framesDone.get();
                    long end = System.nanoTime() + 1_000_000_000L;
                    while (framesDone.get() == seen && System.nanoTime() < end) sleep(1);
                })
                .build();
        GLTestContext.get().run(gl -> {
            GpuAndReference view = new GpuAndReference(gl, shown);
            try {
                RenderComparison first = view.compare(gl, "before the load", s).assertMatches();
                CompletableFuture<Volume> load = CompletableFuture.supplyAsync(() -> read(raw, slow));
                int during = 0;
                while (!load.isDone()) {
                    view.renderer().invalidate();
                    view.renderer().render(gl, s);
                    BufferedImage frame = view.renderer().image(gl);
                    assertEquals(0, ImageDifference.of(first.gpu(), frame).max(), "frame " + during);
                    during++;
                    framesDone.incrementAndGet();
                }
                Volume loaded = load.get();
                assertTrue(during >= 3, "the read spanned " + during + " frames");
                assertTrue(reader.get() != Thread.currentThread(), "the read ran off the GL thread");
                assertArrayEquals(bytes(DATA), bytes(loaded));
                System.out.println(during + " frames rendered while the volume loaded; "
                        + GpuAndReference.compareOnce(gl, "the loaded volume", loaded, s)
                                .assertMatches());
            } finally {
                view.dispose(gl);
            }
            return null;
        });
    }

    private static Volume read(Path file, ReadOptions options) {
        try {
            return Volumes.read(file, options);
        } catch (VolumeException e) {
            throw new IllegalStateException(e);
        }
    }

    private static void sleep(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
