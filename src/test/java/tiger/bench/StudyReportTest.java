package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class StudyReportTest {
    private static final Study STUDY = new Study() {
        @Override
        public String name() {
            return "demo";
        }

        @Override
        public String title() {
            return "Demo study";
        }

        @Override
        public void run(BenchRun run, StudyReport report) {}
    };

    @Test
    void writesPrefixedFilesAndLinksThemFromItsSection(@TempDir Path dir) throws Exception {
        System.setProperty("java.awt.headless", "true");
        StudyReport report = new StudyReport(STUDY, dir);
        XYSeries s = new XYSeries("engine");
        s.add(1, 2);
        s.add(10, 30);
        report.summary(new Table("a").row(1))
                .csv("data.csv", new Table("a").row(1))
                .figure(
                        "plot.png",
                        Charts.scaling("t", "x (px)", "y (ms)", new XYSeriesCollection(s), new XYSeriesCollection()),
                        "a plot")
                .check("it works", true, "yes");
        assertEquals("a\n1\n", Files.readString(dir.resolve("demo-data.csv")));
        assertTrue(Files.size(dir.resolve("demo-plot.png")) > 0);
        String md = report.markdown();
        assertTrue(
                md.contains("](demo-data.csv)")
                        && md.contains("![a plot](demo-plot.png)")
                        && md.contains("**Check passed:** it works"),
                md);
        assertEquals(1, report.summaries().size());
        assertEquals(List.of(new StudyReport.Check("demo", "it works", true, "yes")), report.checks());
    }

    @Test
    void theRunReportListsEveryCheck(@TempDir Path dir) throws Exception {
        StudyReport report = new StudyReport(STUDY, dir).check("error falls", false, "not in 1 series");
        Machine machine = new Machine("EGL_ES: test", "cpu", 2, "jvm", "os", "today", "unset");
        Path file = dir.resolve("report.md");
        RunReport.write(
                file,
                machine,
                RunProfile.quickRun(),
                "wall clock",
                "0.1 0.2 0.3",
                "0.4 0.5 0.6",
                90,
                List.of(),
                List.of(report));
        String md = Files.readString(file);
        assertTrue(
                md.contains("## Demo study") && md.contains("| demo | error falls | FAILED | not in 1 series |"), md);
        assertFalse(md.contains("None ran."));
    }
}
