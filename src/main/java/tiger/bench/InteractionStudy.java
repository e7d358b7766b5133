package tiger.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.jfree.data.category.DefaultCategoryDataset;

/**
 * Interaction (issue 12): the real viewer driven by scripted input, an orbit drag and a TF thumb drag of
 * {@value InteractionDriver#EVENTS} events at {@value InteractionDriver#HZ} Hz, on the engine, CThead and the bunny
 * at 640², with the default TF and shading, progressive refinement on and off. The measuring runs in a process of
 * its own with a display ({@link InteractionDriver}): this one is headless, and with no X display the study starts
 * it under {@code xvfb-run}. Goals with progressive refinement on: at least 15 frames per second during the drag,
 * the first frame within 100 ms, the exact image within 1.5× the view's own one-shot frame time (a request into the
 * idle view until its exact image is on screen) of the last event, the EDT never stalled over 20 ms, and the settled image the one-shot render bit for bit.
 */
final class InteractionStudy implements Study {
    private static final List<String> DATASETS = List.of("engine", "cthead", "bunny_ct");
    private static final String[] METRICS = {"fps_during", "first_frame_ms", "settle_ms", "edt_max_stall_ms"};

    @Override
    public String name() {
        return "interaction";
    }

    @Override
    public String title() {
        return "Interaction: scripted drags in the viewer, progressive refinement on and off";
    }

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        int repetitions = run.profile().quick() ? 1 : 5;
        Path raw = report.file("runs.csv");
        runDriver(raw, repetitions, DATASETS);
        List<String> lines = Files.readAllLines(raw);
        InteractionDriver.checkHeader(lines, raw, InteractionDriver.HEADER);
        Map<String, List<String[]>> byConfig = new LinkedHashMap<>();
        for (String line : lines.subList(1, lines.size())) {
            String[] cells = line.split(",", -1); // keeps an empty last cell
            byConfig.computeIfAbsent(cells[0] + "," + cells[1] + "," + cells[2], k -> new ArrayList<>())
                    .add(cells);
        }
        Table csv = new Table(
                "dataset",
                "interaction",
                "progressive",
                "fps_during",
                "first_frame_ms",
                "settle_ms",
                "edt_max_stall_ms",
                "final_equals_oneshot");
        Table shown = new Table(
                "dataset",
                "interaction",
                "progressive",
                "fps during",
                "first frame ms",
                "settle ms",
                "one-shot ms",
                "settle / one-shot",
                "view one-shot ms",
                "settle / view one-shot",
                "EDT max stall ms",
                "final = one-shot");
        Table summary =
                new Table("dataset", "drag", "progr.", "fps", "first ms", "settle / view 1-shot", "EDT ms", "exact");
        DefaultCategoryDataset fpsChart = new DefaultCategoryDataset(), settleChart = new DefaultCategoryDataset();
        for (List<String[]> runs : byConfig.values()) {
            String dataset = runs.get(0)[0], interaction = runs.get(0)[1];
            boolean progressive = Boolean.parseBoolean(runs.get(0)[2]);
            Spread[] m = new Spread[METRICS.length];
            for (int i = 0; i < METRICS.length; i++) m[i] = column(runs, 4 + i);
            Spread oneShot = column(runs, 9);
            double[] ratios = runs.stream()
                    .mapToDouble(r -> Double.parseDouble(r[6]) / Double.parseDouble(r[9]))
                    .toArray();
            Spread ratio = Spread.of(ratios);
            Spread viewOneShot = column(runs, 11);
            Spread viewRatio = Spread.of(runs.stream()
                    .mapToDouble(r -> Double.parseDouble(r[6]) / Double.parseDouble(r[11]))
                    .toArray());
            boolean exact = runs.stream().allMatch(r -> Boolean.parseBoolean(r[8]));
            csv.row(
                    dataset,
                    interaction,
                    progressive,
                    Formats.fixed(m[0].median(), 1),
                    Formats.fixed(m[1].median(), 1),
                    Formats.fixed(m[2].median(), 1),
                    Formats.fixed(m[3].median(), 1),
                    exact);
            shown.row(
                    dataset,
                    interaction,
                    progressive ? "on" : "off",
                    m[0].describe(1),
                    m[1].describe(0),
                    m[2].describe(0),
                    oneShot.describe(0),
                    ratio.describe(2),
                    viewOneShot.describe(0),
                    viewRatio.describe(2),
                    m[3].describe(1),
                    exact);
            summary.row(
                    dataset,
                    interaction,
                    progressive ? "on" : "off",
                    Formats.fixed(m[0].median(), 1),
                    Formats.fixed(m[1].median(), 0),
                    Formats.fixed(viewRatio.median(), 2),
                    Formats.fixed(m[3].median(), 1),
                    exact);
            String series = "progressive " + (progressive ? "on" : "off"), category = dataset + " " + interaction;
            fpsChart.addValue(m[0].median(), series, category);
            settleChart.addValue(viewRatio.median(), series, category);
            if (progressive) {
                String at = dataset + " " + interaction + ": ";
                report.check(at + "fps during the drag >= 15", m[0].median() >= 15, m[0].describe(1));
                report.check(at + "first frame <= 100 ms", m[1].median() <= 100, m[1].describe(0) + " ms");
                report.check(
                        at + "settle <= 1.5x the view's one-shot frame",
                        viewRatio.median() <= 1.5,
                        viewRatio.describe(2) + "x (" + ratio.describe(2) + "x the passes' one-shot)");
                report.check(at + "EDT stall <= 20 ms", m[3].median() <= 20, m[3].describe(1) + " ms");
                report.check(at + "the settled image is the one-shot render", exact, exact ? "bit for bit" : "differs");
            }
        }
        Path table = raw.resolveSibling("interaction.csv");
        csv.writeCsv(table);
        report.heading(title());
        report.paragraph("The viewer (`ViewerFrame`) with the middle-band TF and default shading, its 3D view at "
                + InteractionDriver.SIZE + "×" + InteractionDriver.SIZE + ", under Xvfb on desktop GL. Each drag is "
                + InteractionDriver.EVENTS + " mouse events posted to the event queue at " + (int) InteractionDriver.HZ
                + " Hz (orbit: 4 px right and 1 px down per event on the view; TF: the middle thumb 2 px right per event), "
                + "after " + InteractionDriver.WARM_UP_ROUNDS + " untimed rounds of the four drags (the JIT compiles "
                + "the editor's painting over the first drags); " + repetitions
                + " repetition(s) per row, medians with [quartiles] where there "
                + "are several. fps during: frames shown while the events arrive over that time; first frame: from the "
                + "first event to the first frame of a changed picture; settle: from the last event to the exact image "
                + "on screen; one-shot: `HeadlessRenderer.time` of the settled settings in the same process (the passes alone); "
                + "view one-shot: from a request into the idle view to its exact image on screen, as settle is measured "
                + "(median of 3), the goal's denominator; EDT stall: "
                + "the longest delay of a probe event posted every " + tiger.ui.EdtProbe.PERIOD_MS + " ms from the "
                + "first event to the settled frame. Medians of the per-run ratios.");
        report.paragraph("Data: [`interaction.csv`](interaction.csv) (medians), [`" + raw.getFileName() + "`]("
                + raw.getFileName() + ") (every run).");
        report.table(shown).summary(summary);
        report.figure(
                "fps.png",
                Charts.bars(
                        "Frames shown per second during a 60 Hz drag, 640×640",
                        "dataset and drag",
                        "frames per second",
                        fpsChart),
                "Frames per second during the drag (goal with progressive on: 15)");
        report.figure(
                "settle.png",
                Charts.bars(
                        "Time to the exact image after the last event, over the view's one-shot frame",
                        "dataset and drag",
                        "settle / view one-shot",
                        settleChart),
                "Settle time over the view's one-shot frame time (goal: 1.5)");
    }

    /** {@return the spread of column {@code index} over the driver's rows} */
    static Spread column(List<String[]> runs, int index) {
        return Spread.of(
                runs.stream().mapToDouble(r -> Double.parseDouble(r[index])).toArray());
    }

    /**
     * Runs {@link InteractionDriver} in a JVM of its own, on this display or under xvfb-run when there is none.
     * @param what the datasets, or the large study's {@code --store} arguments
     */
    static void runDriver(Path out, int repetitions, List<String> what) throws Exception {
        List<String> cmd = new ArrayList<>();
        String display = System.getenv("DISPLAY");
        if (display == null || display.isEmpty()) cmd.addAll(List.of("xvfb-run", "-a", "-s", "-screen 0 1600x1000x24"));
        cmd.addAll(List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx8g",
                "-Dtiger.shared=" + System.getProperty("tiger.shared", "../shared"),
                "-cp",
                System.getProperty("java.class.path"),
                InteractionDriver.class.getName(),
                out.toString(),
                String.valueOf(repetitions)));
        cmd.addAll(what);
        ProcessBuilder pb = new ProcessBuilder(cmd).inheritIO();
        pb.environment().remove("EGL_PLATFORM"); // the driver renders on desktop GL under its display
        int status = pb.start().waitFor();
        if (status != 0)
            throw new IllegalStateException(
                    "the interaction driver failed (exit status " + status + "): " + String.join(" ", cmd));
    }
}
