package tiger.bench;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.Point;
import java.awt.Window;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.FutureTask;
import java.util.function.BooleanSupplier;
import javax.swing.SwingUtilities;
import tiger.math.Camera;
import tiger.render.HeadlessRenderer;
import tiger.render.ImageDifference;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.tf.TransferFunctionPresets;
import tiger.ui.EdtProbe;
import tiger.ui.FrameStage;
import tiger.ui.InputScript;
import tiger.ui.LookAndFeels;
import tiger.ui.StreamState;
import tiger.ui.ViewFrame;
import tiger.ui.ViewerFrame;
import tiger.ui.VolumeView;
import tiger.volume.Volume;
import tiger.volume.brick.OmeZarrBrickSource;
import tiger.volume.zarr.HttpStore;
import tiger.volume.zarr.LocalStore;

/**
 * The interaction study's measuring process, which needs a display (the study starts it under Xvfb): the real
 * viewer on each dataset with its default TF and shading, the 3D view at {@value #SIZE}², scripted drags at
 * {@value #HZ} Hz, progressive refinement on and off. Writes one CSV row per drag:
 * {@code dataset,interaction,progressive,repetition,fps_during,first_frame_ms,settle_ms,edt_max_stall_ms,final_equals_oneshot,oneshot_ms,frames,view_oneshot_ms,final_ms,after_last}:
 * {@code oneshot_ms} is {@link HeadlessRenderer#time} of the settled settings (the passes alone), {@code
 * view_oneshot_ms} the view's own one-shot, from a request into the idle view to its exact image on screen; {@code
 * final_ms} the settled frame's time on the render thread (its passes and readback), {@code after_last} the stages
 * of the frames shown after the last event, first letters ({@code IF}: an interactive frame, then the final).
 * <p>
 * Arguments: the output CSV, the repetitions, then the dataset names; or, for the large study, the output CSV, the
 * repetitions, {@code --store FOLDER HOST_MIB GPU_MIB}: the viewer streaming that store over HTTP ({@link
 * #STORE_HEADER}).
 */
public final class InteractionDriver implements AutoCloseable {
    static final int SIZE = 640;
    static final int EVENTS = 60;
    static final double HZ = 60;
    static final String HEADER = "dataset,interaction,progressive,repetition,fps_during,first_frame_ms,settle_ms,"
            + "edt_max_stall_ms,final_equals_oneshot,oneshot_ms,frames,view_oneshot_ms,final_ms,after_last";
    /**
     * The streamed mode's CSV: one row per orbit drag of the viewer on a store served over HTTP, progressive on, and
     * where its bricks stood at the settled frame.
     */
    static final String STORE_HEADER =
            "repetition,fps_during,first_frame_ms,settle_ms,edt_max_stall_ms,frames,resident_bricks,levels";
    /** Untimed orbit drags of a streamed store before the timed ones: the JIT, and the frame budget's model. */
    private static final int STORE_WARM_UP_DRAGS = 2;
    /**
     * Untimed rounds of the four drags before the timed ones. The JIT compiles the editor's and Swing's painting over
     * the first drags, and on two cores its compiler threads take the processor from the frames: in the first timed
     * orbit after two warm-up rounds the compiler used 130 and 150 ms of CPU while the engine's view settled (411 and
     * 425 ms, two runs), against 0-30 ms in the later repetitions, and that drag's settle was 1.34-1.62 times the
     * view's one-shot in four runs, three of them over 1.5. The JIT's compilation time over each progressive orbit
     * of the engine (one run, ten rounds) was 1532, 213, 472, 56, 206, 152, 57, 73, 20 and 43 ms; over each TF drag
     * it was still 101-586 ms in the sixth to tenth rounds (the editor's painting). The study measures a viewer in
     * use, so it starts after four rounds.
     */
    static final int WARM_UP_ROUNDS = 4;
    /** The view's one-shot is the median of this many. */
    private static final int VIEW_ONESHOTS = 3;

    private static final long TIMEOUT_NS = 300_000_000_000L;

    /** A frame shown, and when (System.nanoTime on the EDT, as it went on screen). */
    private record Shown(ViewFrame frame, long at) {}

    private final ViewerFrame viewer;
    private final VolumeView view;
    private final List<Shown> shown = new ArrayList<>();

    private InteractionDriver(ViewerFrame viewer) {
        this.viewer = viewer;
        this.view = viewer.volumeView();
    }

    public static void main(String[] args) throws Exception {
        Path out = Path.of(args[0]);
        int repetitions = Integer.parseInt(args[1]);
        if (args.length == 6 && args[2].equals("--store")) {
            Files.write(
                    out,
                    measureStore(
                            Path.of(args[3]),
                            Long.parseLong(args[4]) << 20,
                            Long.parseLong(args[5]) << 20,
                            repetitions));
            System.exit(0);
        }
        BenchDatasets datasets = BenchDatasets.shared();
        List<String> rows = new ArrayList<>(List.of(HEADER));
        for (String name : Arrays.asList(args).subList(2, args.length)) {
            Dataset d = datasets.real(name).orElse(null);
            if (d == null) continue;
            System.out.println("interaction: " + name + " " + d.volume());
            rows.addAll(measure(d, repetitions));
            Files.write(out, rows);
        }
        Files.write(out, rows);
        System.exit(0);
    }

    private static List<String> measure(Dataset d, int repetitions) throws Exception {
        List<String> rows = new ArrayList<>();
        try (InteractionDriver driver =
                        show(() -> new ViewerFrame(d.volume(), d.name(), TransferFunctionPresets.middleBand()));
                HeadlessRenderer oneShot = HeadlessRenderer.open(d.volume())) {
            ViewerFrame viewer = driver.viewer;
            driver.fitView();
            driver.await(() -> Arrays.stream(viewer.getOwnedWindows()).noneMatch(Window::isShowing), "the histograms");
            // warm-up, untimed: every shader variant both drags reach compiled (a TF drag changes the TF's pieces),
            // the code they run compiled by the JIT, the frame budget's model measured
            for (int w = 0; w < WARM_UP_ROUNDS; w++) {
                for (String interaction : List.of("orbit", "tf")) {
                    for (boolean progressive : List.of(true, false)) driver.drag(interaction, progressive);
                }
            }
            for (int r = 1; r <= repetitions; r++) {
                for (String interaction : List.of("orbit", "tf")) {
                    for (boolean progressive : List.of(true, false)) {
                        String row = d.name() + "," + interaction + "," + progressive + "," + r + ","
                                + driver.run(interaction, progressive, oneShot);
                        System.out.println("interaction: " + row);
                        rows.add(row);
                    }
                }
            }
        }
        return rows;
    }

    /**
     * The viewer on the store in {@code folder}, served on 127.0.0.1 and opened by URL as a remote store is, within
     * the given budgets: orbit drags, progressive on, each from the default camera's settled frame; the rows of
     * {@link #STORE_HEADER}.
     */
    private static List<String> measureStore(Path folder, long hostBudget, long gpuBudget, int repetitions)
            throws Exception {
        List<String> rows = new ArrayList<>(List.of(STORE_HEADER));
        OmeZarrBrickSource metadata = OmeZarrBrickSource.open(new LocalStore(folder));
        try (StoreServer server = new StoreServer(folder, 4)) {
            OutOfCoreStore store = OutOfCoreStore.open(
                    new HttpStore(server.uri(), HttpStore.Limits.defaults()),
                    LargeStudy.givenRange(metadata),
                    hostBudget,
                    gpuBudget);
            Volume coarsest = store.readCoarsestLevel();
            try (InteractionDriver driver = show(() -> new ViewerFrame(
                    store, coarsest, folder.getFileName().toString(), TransferFunctionPresets.middleBand()))) {
                ViewerFrame viewer = driver.viewer;
                driver.fitView();
                // the study's view: no shading, whose six more reads a sample make a final frame several times longer
                onEdt(() -> {
                    InputScript.setToggle(viewer, "shading", false);
                    return null;
                });
                for (int w = 0; w < STORE_WARM_UP_DRAGS; w++) driver.drag("orbit", true);
                for (int r = 1; r <= repetitions; r++) {
                    Drag d = driver.timedDrag("orbit", true);
                    StreamState at = d.settled().streaming();
                    String row = String.join(
                            ",",
                            String.valueOf(r),
                            Formats.fixed(d.fps(), 1),
                            Formats.fixed(d.firstFrameMs(), 1),
                            Formats.fixed(d.settleMs(), 1),
                            Formats.fixed(d.stallMs(), 1),
                            String.valueOf(d.during().size()),
                            String.valueOf(at.residentBricks()),
                            at.levels().finest() + "-" + at.levels().coarsest());
                    System.out.println("interaction: store " + row);
                    rows.add(row);
                }
            }
        }
        return rows;
    }

    /** A driver of the viewer {@code make} makes on the EDT, shown, that notes each frame as it goes on screen. */
    private static InteractionDriver show(Callable<ViewerFrame> make) throws Exception {
        InteractionDriver driver = new InteractionDriver(onEdt(() -> {
            LookAndFeels.install();
            ViewerFrame f = make.call();
            f.setVisible(true);
            return f;
        }));
        onEdt(() -> {
            driver.view.addFrameListener(f -> driver.shown.add(new Shown(f, System.nanoTime())));
            return null;
        });
        return driver;
    }

    /** Disposes of the viewer, on the EDT. */
    @Override
    public void close() throws Exception {
        onEdt(() -> {
            viewer.dispose();
            return null;
        });
    }

    /** Sizes the window so that the 3D view's surface is SIZE×SIZE. */
    private void fitView() throws Exception {
        Component surface = onEdt(() -> InputScript.viewSurface(viewer));
        for (int attempt = 0; attempt < 5; attempt++) {
            Dimension have = onEdt(surface::getSize);
            if (have.width == SIZE && have.height == SIZE) return;
            onEdt(() -> {
                Dimension f = viewer.getSize();
                viewer.setSize(f.width + SIZE - have.width, f.height + SIZE - have.height);
                viewer.validate();
                return null;
            });
        }
        throw new IllegalStateException(
                "could not size the view to " + SIZE + "x" + SIZE + ": " + onEdt(surface::getSize));
    }

    /** One scripted drag from the viewer's start state, untimed, to its settled frame. */
    private void drag(String interaction, boolean progressive) throws Exception {
        Point from = start(interaction, progressive);
        InputScript.drag(target(interaction), from, dx(interaction), dy(interaction), EVENTS, HZ);
        awaitFinal();
    }

    /** Pixels a drag moves per event, right: 4 on the view (an orbit), 2 on the TF thumb. */
    private static int dx(String interaction) {
        return interaction.equals("orbit") ? 4 : 2;
    }

    /** Pixels a drag moves per event, down: 1 on the view, none on the thumb. */
    private static int dy(String interaction) {
        return interaction.equals("orbit") ? 1 : 0;
    }

    /** Puts the viewer in its start state for a drag and waits for its final frame; {@return where the drag starts} */
    private Point start(String interaction, boolean progressive) throws Exception {
        Point from = onEdt(() -> {
            view.setProgressive(progressive);
            viewer.editor().getModel().setValue(TransferFunctionPresets.middleBand());
            view.setCamera(Camera.defaults());
            return interaction.equals("orbit") ? new Point(SIZE / 2, SIZE / 2) : InputScript.thumbPoint(viewer, 1);
        });
        awaitFinal();
        return from;
    }

    /** The component a drag of {@code interaction} works on. */
    private Component target(String interaction) throws Exception {
        return onEdt(() -> interaction.equals("orbit") ? InputScript.viewSurface(viewer) : InputScript.slider(viewer));
    }

    /**
     * What one timed drag showed: frames per second while its events arrived, the first changed frame after its
     * first event, the time from its last event to the exact image, the EDT's longest stall, the frame it settled on
     * and every frame shown from its first event, and when its last event was posted.
     */
    private record Drag(
            double fps,
            double firstFrameMs,
            double settleMs,
            double stallMs,
            ViewFrame settled,
            List<Shown> during,
            long lastEvent) {}

    /** One scripted drag from the viewer's start state, timed to its settled frame. */
    private Drag timedDrag(String interaction, boolean progressive) throws Exception {
        Point from = start(interaction, progressive);
        Component target = target(interaction);
        int before = onEdt(shown::size);
        RenderSettings start = onEdt(view::settings);
        long[] posted;
        double stall;
        ViewFrame settled;
        long settledAt;
        try (EdtProbe probe = new EdtProbe()) {
            posted = InputScript.drag(target, from, dx(interaction), dy(interaction), EVENTS, HZ);
            settled = awaitFinal();
            settledAt = onEdt(() -> shown.get(shown.size() - 1).at());
            probe.close();
            stall = probe.maxStallMs();
        }
        List<Shown> during = onEdt(() -> List.copyOf(shown.subList(before, shown.size())));
        long first = posted[0], last = posted[posted.length - 1];
        long inDrag =
                during.stream().filter(s -> s.at() >= first && s.at() <= last).count();
        double firstFrameMs = during.stream()
                .filter(s -> !s.frame()
                        .settings()
                        .equals(start.toBuilder().size(SIZE, SIZE).build()))
                .mapToDouble(s -> (s.at() - first) / 1e6)
                .min()
                .orElse(Double.NaN);
        return new Drag(
                inDrag / ((last - first) / 1e9), firstFrameMs, (settledAt - last) / 1e6, stall, settled, during, last);
    }

    /** One scripted drag from the viewer's start state; the CSV cells from fps_during on. */
    private String run(String interaction, boolean progressive, HeadlessRenderer oneShot) throws Exception {
        Drag d = timedDrag(interaction, progressive);
        ViewFrame settled = d.settled();
        boolean equal = ImageDifference.of(oneShot.image(settled.settings()), settled.image())
                        .max()
                == 0;
        double oneShotMs = Spread.of(oneShot.time(settled.settings(), 3)).median();
        double viewOneShotMs = viewOneShotMs(settled.settings());
        return String.join(
                ",",
                Formats.fixed(d.fps(), 1),
                Formats.fixed(d.firstFrameMs(), 1),
                Formats.fixed(d.settleMs(), 1),
                Formats.fixed(d.stallMs(), 1),
                String.valueOf(equal),
                Formats.fixed(oneShotMs, 1),
                String.valueOf(d.during().size()),
                Formats.fixed(viewOneShotMs, 1),
                Formats.fixed(settled.milliseconds(), 1),
                d.during().stream()
                        .filter(s -> s.at() > d.lastEvent())
                        .map(s -> s.frame().stage().name().substring(0, 1))
                        .collect(java.util.stream.Collectors.joining()));
    }

    /**
     * The view's own one-shot frame time of {@code settled}: from posting it into the idle view to its exact image
     * on screen, as the settle time is measured (the final's passes, readback, upload and hand-off to the EDT), the
     * median of {@value #VIEW_ONESHOTS}. Each follows the final frame of the settings with shading toggled, so the
     * request is neither an interaction nor the frame on screen.
     */
    private double viewOneShotMs(RenderSettings settled) throws Exception {
        RenderSettings other = settled.toBuilder()
                .shading(settled.shading() == null ? Shading.DEFAULT : null)
                .build();
        double[] ms = new double[VIEW_ONESHOTS];
        for (int i = 0; i < ms.length; i++) {
            onEdt(() -> {
                view.setSettings(other);
                return null;
            });
            awaitFinal();
            long posted = onEdt(() -> {
                view.setSettings(settled);
                return System.nanoTime();
            });
            awaitFinal();
            ms[i] = (onEdt(() -> shown.get(shown.size() - 1).at()) - posted) / 1e6;
        }
        return Spread.of(ms).median();
    }

    /** The final frame of the view's present settings, once shown. */
    private ViewFrame awaitFinal() throws Exception {
        ViewFrame[] f = new ViewFrame[1];
        await(
                () -> {
                    f[0] = onEdtUnchecked(() -> {
                        ViewFrame s = view.shownFrame();
                        return s != null
                                        && s.stage() == FrameStage.FINAL
                                        && s.volume() == view.volume()
                                        && s.settings()
                                                .equals(view.settings().toBuilder()
                                                        .size(SIZE, SIZE)
                                                        .build())
                                ? s
                                : null;
                    });
                    return f[0] != null;
                },
                "the final frame");
        return f[0];
    }

    private void await(BooleanSupplier condition, String what) {
        long end = System.nanoTime() + TIMEOUT_NS;
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > end) throw new IllegalStateException("timed out waiting for " + what);
            java.util.concurrent.locks.LockSupport.parkNanos(2_000_000);
        }
    }

    private static <T> T onEdtUnchecked(Callable<T> call) {
        try {
            return onEdt(call);
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    private static <T> T onEdt(Callable<T> call) throws Exception {
        FutureTask<T> task = new FutureTask<>(call);
        SwingUtilities.invokeAndWait(task);
        return task.get();
    }

    /** Refuses {@code file}'s {@code lines} unless they start with {@code header}, one of the driver's. */
    static void checkHeader(List<String> lines, Path file, String header) throws IOException {
        if (lines.isEmpty() || !lines.get(0).equals(header))
            throw new IOException(file + ": not the interaction driver's output");
    }
}
