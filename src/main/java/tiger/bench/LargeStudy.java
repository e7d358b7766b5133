package tiger.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.function.ToDoubleFunction;
import java.util.function.ToLongFunction;
import tiger.render.ImageDifference;
import tiger.render.RenderSettings;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.ValueRange;
import tiger.volume.brick.OmeZarrBrickSource;
import tiger.volume.zarr.LocalStore;

/**
 * Issue 18 at scale: a store served over HTTP on 127.0.0.1 ({@link StoreServer}, started and stopped here) and
 * viewed out of core within a host and a GPU budget ({@link StreamedViewing}): time to the first image, frames per
 * second while orbiting with the view's interactive frames, time to the exact image after the camera rests, bytes
 * fetched, and peak host and GPU memory against the budgets, each judged against the goals. Beside it, a
 * volume that fits in core streamed the same way against its one-texture render and the float64 reference ({@link
 * StreamedEquality}). Runs only when named: its store ({@code ./tiger generate-large}) takes about an hour to make.
 */
final class LargeStudy implements Study {
    /** The view's size: the viewer's 3D view is about this large. */
    static final int WIDTH = 640, HEIGHT = 480;
    /** The in-core comparison's size: the float64 reference takes seconds per image at it on two cores. */
    private static final int EQUALITY_WIDTH = 320, EQUALITY_HEIGHT = 240;

    private static final double FIRST_IMAGE_GOAL_MS = 2000, ORBIT_GOAL_FPS = 10, EXACT_GOAL_MS = 30_000;
    /** The interaction study's rules (issue 12), which hold in the viewer while bricks stream. */
    private static final double DRAG_GOAL_FPS = 15, FIRST_FRAME_GOAL_MS = 100, EDT_STALL_GOAL_MS = 20;
    /** The bricked path's tolerance against one texture (BrickedGLTest) and the contract's against the reference. */
    private static final double IN_CORE_RMSE = 0.05, REFERENCE_RMSE = 0.5;

    private static final int IN_CORE_MAX = 1, REFERENCE_MAX = 3;

    @Override
    public String name() {
        return "large";
    }

    @Override
    public String title() {
        return "Large volumes out of core (issue 18)";
    }

    @Override
    public boolean byDefault() {
        return false;
    }

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        LargeStore large = run.large();
        equality(run, report);
        Path store = large.store();
        if (!Files.isRegularFile(store.resolve(".zattrs"))) {
            report.check(
                    "the large store exists",
                    false,
                    "no OME-Zarr store at " + store.toAbsolutePath().normalize() + ": make it with `./tiger"
                            + " generate-large --out " + store + "` (4096×4096×2048 uint16, about an hour on two"
                            + " cores, 15 GB on disk), or give `--store DIR`");
            return;
        }
        viewing(run, report, large);
        viewerDrags(run, report, large);
    }

    /** The large store viewed {@code repetitions} times, each from a fresh open. */
    private static void viewing(BenchRun run, StudyReport report, LargeStore large) throws Exception {
        OmeZarrBrickSource metadata = OmeZarrBrickSource.open(new LocalStore(large.store()));
        Optional<ValueRange> stated = metadata.image().valueRange();
        ValueRange range = stated.orElse(givenRange(metadata));
        int[] n = metadata.dimensions(0);
        RenderSettings view = RenderSettings.builder(WIDTH, HEIGHT)
                .transferFunction1D(TransferFunctionPresets.middleBand().bake(256))
                .build();
        Orbit orbit = Orbit.ring(run.profile().quick() ? 24 : 72);
        int repetitions = run.profile().repetitions();
        report.paragraph("Store `" + large.store() + "`: " + n[0] + "×" + n[1] + "×" + n[2] + ", "
                + metadata.levelCount() + " levels, served by `StoreServer` on 127.0.0.1 and read over `HttpStore`;"
                + " value range " + range.lo() + " .. " + range.hi()
                + (stated.isPresent()
                        ? " (the store's omero window)"
                        : " (the store states no omero window: the range `./tiger generate-large` writes, as the"
                                + " store is taken to be its)")
                + ". Host budget " + Formats.mebibytes(large.hostBudgetBytes()) + ", GPU budget "
                + Formats.mebibytes(large.gpuBudgetBytes()) + "; view " + WIDTH + "×" + HEIGHT + ", the middle-band"
                + " TF, level-of-detail bias 0 (each sample's footprint level); " + repetitions + " viewing(s), each"
                + " from a fresh open: the first image (the view's interactive frame before any was measured, an"
                + " eighth of each side at 8 times the step, upsampled), the first final image (the view's final frame in bands, with"
                + " the bricks at hand), an orbit of "
                + orbit.size() + " interactive frames (`FrameBudget`, the viewer's, 50 ms), then final frames in"
                + " bands at the last camera until one had every brick it needed.");
        Table runs = new Table(
                "viewing",
                "open_ms",
                "coarsest_ms",
                "first_image_ms",
                "first_final_ms",
                "orbit_fps",
                "orbit_median_side",
                "orbit_median_step",
                "settle_ms",
                "settle_frames",
                "final_frame_median_ms",
                "exact_is_one_shot",
                "bricks_resident",
                "atlas_slots",
                "brick_bytes_fetched",
                "http_requests",
                "http_bytes",
                "cache_peak_bytes",
                "heap_peak_bytes",
                "gpu_bytes");
        StreamedViewing.Result[] results = new StreamedViewing.Result[repetitions];
        try (StoreServer server = new StoreServer(large.store(), 4)) {
            StreamedViewing viewing = new StreamedViewing(server, givenRange(metadata), large, view);
            for (int r = 0; r < repetitions; r++) {
                results[r] = run.onGl(gl -> viewing.run(gl, orbit));
                StreamedViewing.Result v = results[r];
                run.log("large: viewing " + (r + 1) + ": first image " + Formats.fixed(v.firstImageMs(), 0)
                        + " ms, orbit " + Formats.fixed(v.orbitFps(), 1) + " fps, exact after "
                        + Formats.fixed(v.settleMs(), 0) + " ms (" + v.settleFrames() + " frames), "
                        + Formats.mebibytes(v.httpBytes()) + " MiB over HTTP");
                runs.row(
                        r + 1,
                        Formats.fixed(v.openMs(), 1),
                        Formats.fixed(v.coarsestMs(), 1),
                        Formats.fixed(v.firstImageMs(), 1),
                        Formats.fixed(v.firstFinalMs(), 1),
                        Formats.fixed(v.orbitFps(), 2),
                        Spread.of(Arrays.stream(v.orbitSides()).asDoubleStream().toArray())
                                .median(),
                        Spread.of(v.orbitSteps()).median(),
                        Formats.fixed(v.settleMs(), 1),
                        v.settleFrames(),
                        Formats.fixed(Spread.of(v.finalFrameMs()).median(), 1),
                        v.exactIsOneShot(),
                        v.bricksResident(),
                        v.atlasSlots(),
                        v.cache().bytesFetched(),
                        v.httpRequests(),
                        v.httpBytes(),
                        v.cache().peakBytes(),
                        v.heapPeakBytes(),
                        v.gpuBytes());
            }
        }
        report.csv("runs.csv", runs);
        Spread first = spread(results, StreamedViewing.Result::firstImageMs),
                fps = spread(results, StreamedViewing.Result::orbitFps),
                settle = spread(results, StreamedViewing.Result::settleMs),
                http = spread(results, v -> v.httpBytes() / 1048576.0);
        long cachePeak = max(results, v -> v.cache().peakBytes()), heapPeak = max(results, v -> v.heapPeakBytes());
        long gpu = max(results, v -> v.gpuBytes());
        report.summary(new Table("measure", "median [quartiles] over " + repetitions, "goal")
                .row("open to first image, ms", first.describe(0), "≤ " + Formats.fixed(FIRST_IMAGE_GOAL_MS, 0))
                .row(
                        "open to first final image, ms",
                        spread(results, StreamedViewing.Result::firstFinalMs).describe(0),
                        "")
                .row("orbit, interactive frames/s", fps.describe(1), "≥ " + Formats.fixed(ORBIT_GOAL_FPS, 0))
                .row("rest to exact image, ms", settle.describe(0), "≤ " + Formats.fixed(EXACT_GOAL_MS, 0))
                .row(
                        "final frames to the exact one",
                        spread(results, StreamedViewing.Result::settleFrames).describe(0),
                        "")
                .row("fetched over HTTP, MiB", http.describe(1), "")
                .row(
                        "brick cache peak, MiB (most)",
                        Formats.mebibytes(cachePeak),
                        Formats.mebibytes(large.hostBudgetBytes()))
                .row("JVM heap peak, MiB (most)", Formats.mebibytes(heapPeak), "")
                .row(
                        "GPU atlas + page tables, MiB",
                        Formats.mebibytes(gpu),
                        Formats.mebibytes(large.gpuBudgetBytes())));
        report.check(
                "first image within " + Formats.fixed(FIRST_IMAGE_GOAL_MS / 1000, 0) + " s of opening",
                first.median() <= FIRST_IMAGE_GOAL_MS,
                "median " + Formats.fixed(first.median(), 0) + " ms over " + repetitions + " viewings");
        report.check(
                "at least " + Formats.fixed(ORBIT_GOAL_FPS, 0) + " frames/s while orbiting",
                fps.median() >= ORBIT_GOAL_FPS,
                "median " + Formats.fixed(fps.median(), 1) + " frames/s");
        report.check(
                "exact image within " + Formats.fixed(EXACT_GOAL_MS / 1000, 0) + " s of rest",
                settle.median() <= EXACT_GOAL_MS,
                "median " + Formats.fixed(settle.median(), 0) + " ms");
        report.check(
                "the exact image is the one-shot render of its settings, bit for bit",
                Arrays.stream(results).allMatch(StreamedViewing.Result::exactIsOneShot),
                Arrays.stream(results)
                                .filter(StreamedViewing.Result::exactIsOneShot)
                                .count() + " of " + repetitions);
        report.check(
                "host memory within the budget: brick cache peak + JVM heap peak",
                cachePeak + heapPeak <= large.hostBudgetBytes(),
                Formats.mebibytes(cachePeak) + " + " + Formats.mebibytes(heapPeak) + " MiB at most, budget "
                        + Formats.mebibytes(large.hostBudgetBytes()) + " MiB");
        report.check(
                "GPU memory within the budget: atlas + page tables",
                gpu <= large.gpuBudgetBytes(),
                Formats.mebibytes(gpu) + " MiB, budget " + Formats.mebibytes(large.gpuBudgetBytes()) + " MiB");
    }

    /**
     * The range a viewing gives the store: none for a store with an omero window, else the one {@code ./tiger
     * generate-large} writes now, as the lead's 64 GiB store was written before it wrote one.
     */
    static ValueRange givenRange(OmeZarrBrickSource metadata) {
        return metadata.image().valueRange().isPresent() ? null : SyntheticPyramid.VALUE_RANGE;
    }

    /**
     * The real viewer on the store over HTTP, in a process with a display ({@link InteractionDriver}): orbit drags
     * while bricks stream, checked against the interaction study's rules, and the exact image after the last event
     * against the rest goal.
     */
    private static void viewerDrags(BenchRun run, StudyReport report, LargeStore large) throws Exception {
        int repetitions = run.profile().quick() ? 1 : 3;
        Path raw = report.file("viewer-runs.csv");
        InteractionStudy.runDriver(
                raw,
                repetitions,
                List.of(
                        "--store",
                        large.store().toString(),
                        String.valueOf(large.hostBudgetBytes() >> 20),
                        String.valueOf(large.gpuBudgetBytes() >> 20)));
        List<String> lines = Files.readAllLines(raw);
        InteractionDriver.checkHeader(lines, raw, InteractionDriver.STORE_HEADER);
        List<String[]> rows = lines.subList(1, lines.size()).stream()
                .map(l -> l.split(",", -1))
                .toList();
        Spread fps = InteractionStudy.column(rows, 1),
                first = InteractionStudy.column(rows, 2),
                settle = InteractionStudy.column(rows, 3),
                stall = InteractionStudy.column(rows, 4);
        report.paragraph("The viewer (`ViewerFrame`) on the same store over HTTP, in a process of its own under Xvfb"
                + " (desktop GL), its 3D view at " + InteractionDriver.SIZE + "×" + InteractionDriver.SIZE + ", the"
                + " middle-band TF with shading off as in the viewings above, progressive on: orbit drags of "
                + InteractionDriver.EVENTS + " events at "
                + (int) InteractionDriver.HZ + " Hz, measured as the interaction study measures them, after "
                + "untimed ones; " + repetitions + " drag(s), each from the default camera's settled frame. Data: [`"
                + raw.getFileName() + "`](" + raw.getFileName() + ").");
        report.table(new Table("measure", "median [quartiles] over " + repetitions, "goal")
                .row("fps during the drag", fps.describe(1), "≥ " + Formats.fixed(DRAG_GOAL_FPS, 0))
                .row("first frame, ms", first.describe(0), "≤ " + Formats.fixed(FIRST_FRAME_GOAL_MS, 0))
                .row("EDT's longest stall, ms", stall.describe(1), "≤ " + Formats.fixed(EDT_STALL_GOAL_MS, 0))
                .row("last event to the exact image, ms", settle.describe(0), "≤ " + Formats.fixed(EXACT_GOAL_MS, 0)));
        String at = "the viewer streaming the store, orbit drag: ";
        report.check(
                at + "fps during the drag >= " + Formats.fixed(DRAG_GOAL_FPS, 0),
                fps.median() >= DRAG_GOAL_FPS,
                fps.describe(1));
        report.check(
                at + "first frame <= " + Formats.fixed(FIRST_FRAME_GOAL_MS, 0) + " ms",
                first.median() <= FIRST_FRAME_GOAL_MS,
                first.describe(0) + " ms");
        report.check(
                at + "EDT stall <= " + Formats.fixed(EDT_STALL_GOAL_MS, 0) + " ms",
                stall.median() <= EDT_STALL_GOAL_MS,
                stall.describe(1) + " ms");
        report.check(
                at + "exact image within " + Formats.fixed(EXACT_GOAL_MS / 1000, 0) + " s of the last event",
                settle.median() <= EXACT_GOAL_MS,
                settle.describe(0) + " ms");
    }

    /** The engine streamed from a store of its own against its one-texture render and the reference. */
    private static void equality(BenchRun run, StudyReport report) throws Exception {
        Optional<Dataset> engine = run.datasets().real("engine");
        if (engine.isEmpty()) {
            report.check("a volume that fits in core renders alike streamed", false, "the engine dataset is missing");
            return;
        }
        RenderSettings s = RenderSettings.builder(EQUALITY_WIDTH, EQUALITY_HEIGHT)
                .transferFunction1D(TransferFunctionPresets.middleBand().bake(256))
                .build();
        StreamedEquality.Result r = StreamedEquality.measure(run, engine.get().volume(), s);
        Measurement inCore = r.frames().get(0), streamed = r.frames().get(1);
        report.heading("A volume that fits in core");
        report.paragraph("The engine (256×256×128 uint8) written as OME-Zarr, served over HTTP and streamed out of"
                + " core (the store's bricks and metadata alone, level 0 everywhere, " + r.settleFrames()
                + " frames until no brick was pending), against the same volume as one texture, at "
                + EQUALITY_WIDTH + "×" + EQUALITY_HEIGHT + " with the middle-band TF. Tolerances: the bricked path's"
                + " (RMSE " + IN_CORE_RMSE + ", max " + IN_CORE_MAX + ", the float32 rounding of the atlas's texture"
                + " coordinates) and the contract's against the reference (RMSE " + REFERENCE_RMSE + ", max "
                + REFERENCE_MAX + ").");
        report.summary(new Table(
                        "renderer",
                        "frame ms, median [quartiles]",
                        "samples per frame",
                        "against in core",
                        "against reference")
                .row(
                        inCore.arm().label(),
                        inCore.spread().describe(1),
                        Formats.significant(inCore.meanSamples()),
                        "—",
                        describe(r.inCoreVsReference()))
                .row(
                        streamed.arm().label(),
                        streamed.spread().describe(1),
                        Formats.significant(streamed.meanSamples()),
                        describe(r.streamedVsInCore()),
                        describe(r.streamedVsReference())));
        report.check(
                "a volume that fits in core, streamed, equals its one-texture render",
                r.streamedVsInCore().rmse() <= IN_CORE_RMSE
                        && r.streamedVsInCore().max() <= IN_CORE_MAX,
                describe(r.streamedVsInCore()));
        report.check(
                "it equals the float64 reference within the contract's tolerance",
                r.streamedVsReference().rmse() <= REFERENCE_RMSE
                        && r.streamedVsReference().max() <= REFERENCE_MAX,
                describe(r.streamedVsReference()));
    }

    private static String describe(ImageDifference d) {
        return "RMSE " + Formats.fixed(d.rmse(), 3) + ", max " + d.max() + " (1/255)";
    }

    private static Spread spread(StreamedViewing.Result[] results, ToDoubleFunction<StreamedViewing.Result> f) {
        return Spread.of(Arrays.stream(results).mapToDouble(f).toArray());
    }

    private static long max(StreamedViewing.Result[] results, ToLongFunction<StreamedViewing.Result> f) {
        return Arrays.stream(results).mapToLong(f).max().orElseThrow();
    }
}
