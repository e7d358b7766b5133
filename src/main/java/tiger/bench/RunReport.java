package tiger.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * The run's {@code report.md}: what was measured on which machine and how, then each study's section, then
 * every check. It is self-contained next to its CSV and PNG files, so a results folder can be moved or attached
 * whole.
 */
final class RunReport {
    private RunReport() {}

    /** @param timing how frames were timed ({@link FrameClock#describe()}) */
    static void write(
            Path file,
            Machine machine,
            RunProfile profile,
            String timing,
            String loadBefore,
            String loadAfter,
            double seconds,
            List<String> skipped,
            List<StudyReport> studies)
            throws IOException {
        StringBuilder md = new StringBuilder("# Tiger DVR benchmark\n\n");
        md.append(machine.table().markdown()).append('\n');
        md.append("- Profile: ").append(profile.describe()).append('\n');
        md.append("- Frame time: ").append(timing).append('\n');
        md.append("- Load average (1, 5, 15 min) before: ")
                .append(loadBefore)
                .append("; after: ")
                .append(loadAfter)
                .append('\n');
        md.append("- Duration: ").append(Formats.fixed(seconds / 60, 1)).append(" min\n");
        for (String s : skipped) md.append("- Dataset ").append(s).append('\n');
        md.append('\n');
        for (StudyReport study : studies) {
            md.append("## ").append(study.study().title()).append("\n\n").append(study.markdown());
        }
        md.append("## Checks\n\n");
        Table checks = new Table("study", "check", "outcome", "detail");
        studies.stream()
                .flatMap(s -> s.checks().stream())
                .forEach(c -> checks.row(c.study(), c.what(), c.passed() ? "passed" : "FAILED", c.detail()));
        md.append(checks.rowCount() == 0 ? "None ran.\n" : checks.markdown());
        Files.writeString(file, md.toString());
    }
}
