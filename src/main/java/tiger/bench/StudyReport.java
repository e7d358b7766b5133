package tiger.bench;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.jfree.chart.JFreeChart;

/**
 * What a study hands back: its section of the report in Markdown, the short tables printed to the console, the
 * outcome of its checks, and the run folder its CSV and PNG files go to (file names start with the study's name,
 * so that studies never collide).
 */
public final class StudyReport {
    /** The outcome of a check a study makes of its own results; failed checks make the run exit non-zero. */
    public record Check(String study, String what, boolean passed, String detail) {}

    private final Study study;
    private final Path folder;
    private final StringBuilder markdown = new StringBuilder();
    private final List<Table> summaries = new ArrayList<>();
    private final List<Check> checks = new ArrayList<>();

    public StudyReport(Study study, Path folder) {
        this.study = study;
        this.folder = folder;
    }

    /** The path of the run's file {@code <study>-<suffix>}, e.g. {@code schemes-frames.csv}. */
    public Path file(String suffix) {
        return folder.resolve(study.name() + "-" + suffix);
    }

    public StudyReport heading(String text) {
        markdown.append("### ").append(text).append("\n\n");
        return this;
    }

    public StudyReport paragraph(String text) {
        markdown.append(text).append("\n\n");
        return this;
    }

    public StudyReport table(Table table) {
        markdown.append(table.markdown()).append('\n');
        return this;
    }

    /** Writes the CSV file {@code <study>-<suffix>} and links it. */
    public StudyReport csv(String suffix, Table table) throws IOException {
        Path file = file(suffix);
        table.writeCsv(file);
        markdown.append("Data: [`")
                .append(file.getFileName())
                .append("`](")
                .append(file.getFileName())
                .append(")\n\n");
        return this;
    }

    /** Saves {@code chart} as the PNG {@code <study>-<suffix>} and shows it with {@code caption}. */
    public StudyReport figure(String suffix, JFreeChart chart, String caption) throws IOException {
        Path file = file(suffix);
        Charts.save(chart, file);
        return image(suffix, caption);
    }

    /** Shows the image file {@code <study>-<suffix>}, written by the study or a peer, with {@code caption}. */
    public StudyReport image(String suffix, String caption) {
        String name = file(suffix).getFileName().toString();
        markdown.append("![")
                .append(caption)
                .append("](")
                .append(name)
                .append(")\n\n*")
                .append(caption)
                .append("*\n\n");
        return this;
    }

    /** A table for the console (and the report); keep it short. */
    public StudyReport summary(Table table) {
        summaries.add(table);
        return table(table);
    }

    /** Records a check; its outcome goes to the report, the console and the exit status. */
    public StudyReport check(String what, boolean passed, String detail) {
        checks.add(new Check(study.name(), what, passed, detail));
        markdown.append("**Check ")
                .append(passed ? "passed" : "FAILED")
                .append(":** ")
                .append(what)
                .append(" — ")
                .append(detail)
                .append("\n\n");
        return this;
    }

    public Study study() {
        return study;
    }

    public String markdown() {
        return markdown.toString();
    }

    public List<Table> summaries() {
        return List.copyOf(summaries);
    }

    public List<Check> checks() {
        return List.copyOf(checks);
    }
}
