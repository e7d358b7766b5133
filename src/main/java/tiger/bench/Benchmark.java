package tiger.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import tiger.core.OffscreenContext;

/**
 * {@code tiger bench}: renders offscreen, measures the studies asked for, and writes a results folder with a
 * Markdown report, CSV files and PNG plots; prints each study's short table at the end. Exit status: 0 when every
 * check passed, 1 when a check failed (a study that throws counts as one), 2 for a bad command line, 3 when the
 * run could not start (no GL context, results folder not writable).
 */
public final class Benchmark {
    /** Every study, in the order a run without {@code --study} runs those it runs by default. */
    static final List<Study> STUDIES = List.of(
            new SchemeStudy(),
            new ErrorStudy(),
            new ScalingStudy(),
            new SkippingStudy(),
            new LoadStudy(),
            new VtkPeerStudy(),
            new InteractionStudy(),
            new LargeStudy());

    private Benchmark() {}

    public static void main(String[] args) {
        System.exit(run(args));
    }

    /** Runs the benchmark as {@code tiger bench} would with {@code args}; returns the exit status. */
    public static int run(String[] args) {
        BenchOptions options;
        List<Study> studies;
        try {
            options = BenchOptions.parse(args);
            studies = select(options.studies());
        } catch (IllegalArgumentException e) {
            System.err.println("bench: " + e.getMessage() + "\n" + usage());
            return 2;
        }
        if (options.help()) {
            System.out.println(usage());
            return 0;
        }
        System.setProperty("java.awt.headless", "true");
        Path out = options.out() != null
                ? options.out()
                : Path.of(
                        "results",
                        "bench-" + LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss")));
        try {
            return measure(
                    options.quick() ? RunProfile.quickRun() : RunProfile.fullRun(), studies, out, options.large());
        } catch (Exception e) {
            System.err.println("bench: could not run: " + e);
            e.printStackTrace();
            return 3;
        }
    }

    private static String usage() {
        return BenchOptions.USAGE + "\nstudies: "
                + String.join(", ", STUDIES.stream().map(Study::name).toList());
    }

    private static List<Study> select(List<String> names) {
        if (names.isEmpty()) return STUDIES.stream().filter(Study::byDefault).toList();
        List<Study> chosen = new ArrayList<>();
        for (String name : names) {
            chosen.add(STUDIES.stream()
                    .filter(s -> s.name().equals(name))
                    .findFirst()
                    .orElseThrow(() -> new IllegalArgumentException("unknown study '" + name + "'")));
        }
        return chosen;
    }

    private static int measure(RunProfile profile, List<Study> studies, Path out, LargeStore large) throws Exception {
        Files.createDirectories(out);
        String loadBefore = Machine.loadAverage();
        long start = System.nanoTime();
        try (OffscreenContext context = OffscreenContext.create()) {
            FrameClock clock = context.call(FrameClock::detect);
            Machine machine = Machine.detect(context.info());
            BenchRun run = new BenchRun(context, clock, profile, BenchDatasets.shared(), large);
            run.log("bench: " + machine.gl() + "; " + machine.cpu() + ", " + machine.cores() + " cores; load "
                    + loadBefore);
            run.log("bench: " + profile.describe() + "; frame time by " + clock.describe() + "; results in " + out);
            List<StudyReport> reports = new ArrayList<>();
            for (Study study : studies) {
                StudyReport report = new StudyReport(study, out);
                run.log(study.name() + ": " + study.title());
                long studyStart = System.nanoTime();
                try {
                    study.run(run, report);
                } catch (Exception e) {
                    e.printStackTrace();
                    report.check("the study ran to the end", false, e.toString());
                }
                double minutes = (System.nanoTime() - studyStart) / 60e9;
                report.paragraph("Study duration: " + Formats.fixed(minutes, 1) + " min.");
                run.log(study.name() + ": done in " + Formats.fixed(minutes, 1) + " min");
                reports.add(report);
            }
            context.run(gl -> {
                clock.dispose(gl);
                return null;
            });
            double seconds = (System.nanoTime() - start) / 1e9;
            String loadAfter = Machine.loadAverage();
            RunReport.write(
                    out.resolve("report.md"),
                    machine,
                    profile,
                    clock.describe(),
                    loadBefore,
                    loadAfter,
                    seconds,
                    run.datasets().skipped(),
                    reports);
            return printSummary(reports, out, seconds, loadBefore, loadAfter);
        }
    }

    private static int printSummary(
            List<StudyReport> reports, Path out, double seconds, String loadBefore, String loadAfter) {
        boolean failed = false;
        for (StudyReport report : reports) {
            System.out.println("\n== " + report.study().title());
            for (Table table : report.summaries()) System.out.print(table.text());
            for (StudyReport.Check check : report.checks()) {
                failed |= !check.passed();
                System.out.println("check " + (check.passed() ? "passed" : "FAILED") + ": " + check.what() + " — "
                        + check.detail());
            }
        }
        System.out.println("\nbench: " + Formats.fixed(seconds, 0) + " s, load average " + loadBefore + " before, "
                + loadAfter + " after; report: " + out.resolve("report.md"));
        return failed ? 1 : 0;
    }
}
