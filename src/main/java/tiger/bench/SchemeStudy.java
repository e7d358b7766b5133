package tiger.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.jfree.data.statistics.DefaultBoxAndWhiskerCategoryDataset;
import tiger.render.CompositingMode;
import tiger.render.RenderSettings;

/**
 * Study 1, the thesis's experiment: front-to-back against back-to-front compositing on the four real datasets with
 * the thesis's four TFs, over one orbit. Per dataset × TF a paired t-test of the per-position median frame times
 * says whether the schemes differ beyond the noise, with the mean difference and its 95% interval; the samples per
 * frame say why (front-to-back stops rays once they are opaque, back-to-front walks every ray to the end). One
 * figure per TF, as the thesis had.
 */
final class SchemeStudy implements Study {
    private static final CompositingMode[] SCHEMES = {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT};

    @Override
    public String name() {
        return "schemes";
    }

    @Override
    public String title() {
        return "Study 1: front-to-back against back-to-front";
    }

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        int size = run.profile().quick() ? 128 : 512;
        Orbit orbit = run.orbit();
        List<BenchTransferFunction> tfs = BenchTransferFunction.thesis();
        Table frames = new Table(
                "dataset", "tf", "scheme", "position", "azimuth_deg", "repetition", "ms", "gpu_ms", "wall_ms");
        Table tests = new Table(
                "dataset",
                "tf",
                "pairs",
                "ftb_median_ms",
                "ftb_q1_ms",
                "ftb_q3_ms",
                "btf_median_ms",
                "btf_q1_ms",
                "btf_q3_ms",
                "mean_difference_ms",
                "ci95_low_ms",
                "ci95_high_ms",
                "t",
                "p",
                "ftb_samples_per_frame",
                "btf_samples_per_frame");
        Table summary = new Table("dataset", "TF", "ftb ms", "btf ms", "ftb − btf ms (95% CI)", "p", "samples ftb/btf");
        Map<String, DefaultBoxAndWhiskerCategoryDataset> boxes = new LinkedHashMap<>();
        tfs.forEach(tf -> boxes.put(tf.id(), new DefaultBoxAndWhiskerCategoryDataset()));
        int fasterFtb = 0, fasterBtf = 0, cases = 0;

        for (Dataset dataset : run.datasets().real(BenchDatasets.REAL)) {
            run.log("schemes: " + dataset.name() + " " + dataset.volume() + ", " + size + "², " + tfs.size() + " TFs");
            List<List<Measurement>> byTf = measure(run, dataset, tfs, orbit, size);
            for (int t = 0; t < tfs.size(); t++) {
                BenchTransferFunction tf = tfs.get(t);
                Measurement ftb = byTf.get(t).get(0), btf = byTf.get(t).get(1);
                for (Measurement m : byTf.get(t)) {
                    for (Measurement.Frame f : m.frames()) {
                        frames.row(
                                dataset.name(),
                                tf.id(),
                                m.arm().label(),
                                f.position(),
                                orbit.camera(f.position()).azimuth(),
                                f.repetition(),
                                f.time().ms(),
                                f.time().gpuMs(),
                                f.time().wallMs());
                    }
                    boxes.get(tf.id())
                            .add(Arrays.stream(m.ms()).boxed().toList(), m.arm().label(), dataset.name());
                }
                Spread a = ftb.spread(), b = btf.spread();
                PairedTest test = PairedTest.of(ftb.medianPerPosition(), btf.medianPerPosition());
                tests.row(
                        dataset.name(),
                        tf.id(),
                        test.n(),
                        a.median(),
                        a.q1(),
                        a.q3(),
                        b.median(),
                        b.q1(),
                        b.q3(),
                        test.meanDifference(),
                        test.low(),
                        test.high(),
                        test.t(),
                        test.p(),
                        ftb.meanSamples(),
                        btf.meanSamples());
                summary.row(
                        dataset.name(),
                        tf.title(),
                        a.describe(1),
                        b.describe(1),
                        Formats.fixed(test.meanDifference(), 1) + " (" + Formats.fixed(test.low(), 1) + ", "
                                + Formats.fixed(test.high(), 1) + ")",
                        Formats.significant(test.p()),
                        Formats.fixed(ftb.meanSamples() / btf.meanSamples(), 2));
                cases++;
                if (test.significant()) {
                    if (test.meanDifference() < 0) fasterFtb++;
                    else fasterBtf++;
                }
            }
        }
        if (cases == 0) {
            report.paragraph(
                    "No real dataset could be read, so the study did not run (see the skipped datasets above).");
            return;
        }
        report.paragraph("Each dataset × TF rendered " + size + "×" + size + " at step " + RenderSettings.DEFAULT_STEP
                + " voxel with the renderer's defaults (empty-space skipping "
                + (tfs.get(0)
                                .applyTo(RenderSettings.builder(size, size))
                                .build()
                                .skipEmptySpace()
                        ? "on"
                        : "off")
                + "), early termination at "
                + RenderSettings.DEFAULT_ERT_THRESHOLD + " for front-to-back, over "
                + orbit.size() + " orbit positions (azimuth every " + Formats.fixed(360.0 / orbit.size(), 0)
                + "°, elevation 20°, distance 3) × " + run.profile().repetitions() + " repetition(s), the two schemes "
                + "interleaved. Frame times are medians [quartiles] over all frames; the t-test pairs the schemes' "
                + "median times at each position (n = positions). Samples: samples taken per frame, front-to-back over "
                + "back-to-front (below 1: early termination saved work).");
        report.summary(summary);
        report.paragraph("At p < 0.05, front-to-back was faster in " + fasterFtb + " of " + cases
                + " dataset × TF cases and back-to-front in " + fasterBtf
                + "; the rest show no difference beyond the noise.");
        report.csv("ttest.csv", tests).csv("frames.csv", frames);
        for (BenchTransferFunction tf : tfs) {
            report.figure(
                    tf.id() + ".png",
                    Charts.boxPlot(
                            "Front-to-back vs back-to-front, " + tf.title() + ", " + size + "×" + size,
                            "dataset",
                            "frame time (ms)",
                            boxes.get(tf.id())),
                    tf.title() + ": frame time per dataset and scheme over the orbit (box: quartiles, line: median)");
        }
    }

    /** Both schemes with every TF on {@code dataset}, as [TF][scheme] in the orders of {@code tfs} and {@link #SCHEMES}. */
    private static List<List<Measurement>> measure(
            BenchRun run, Dataset dataset, List<BenchTransferFunction> tfs, Orbit orbit, int size) throws Exception {
        return run.onGl(gl -> {
            GpuScene scene = GpuScene.upload(gl, dataset.volume(), false);
            try {
                List<List<Measurement>> results = new ArrayList<>();
                for (BenchTransferFunction tf : tfs) {
                    List<Arm> arms = Arrays.stream(SCHEMES)
                            .map(mode -> new Arm(
                                    mode.cliName(),
                                    scene.renderer(),
                                    tf.applyTo(RenderSettings.builder(size, size)
                                                    .mode(mode))
                                            .build()))
                            .toList();
                    results.add(run.sampler().measure(gl, orbit, arms));
                }
                return results;
            } finally {
                scene.dispose(gl);
            }
        });
    }
}
