package tiger.bench;

import java.util.ArrayList;
import java.util.List;
import org.jfree.data.category.DefaultCategoryDataset;
import tiger.render.RenderSettings;

/**
 * Skipping (issue 7): front-to-back frame time with every skip on against none, and each skip alone — empty-space
 * leaps over the occupancy grid, and early ray termination at 0.99 — on the four real datasets with the thesis's
 * four TFs, over one orbit. Every arm renders the same picture (the skips are exact, and tests hold them to it);
 * the goal is at least 3× overall on the sparse data (engine, bunny, VHF head). Pass and upload skipping are
 * measured apart: a frame whose settings did not change, and a frame after a TF edit; and an empty frame (a
 * transparent TF), which should cost at most 5% of a full one (issue 13).
 */
final class SkippingStudy implements Study {
    private static final List<String> SPARSE = List.of("engine", "bunny_ct", "vhf_head_ct");
    /** Nothing anywhere: the empty frame's TF. */
    private static final tiger.tf.TransferFunctionImage TRANSPARENT =
            tiger.tf.TransferFunctionImage.fromRgba(1, 1, new float[] {1, 1, 1, 0});

    @Override
    public String name() {
        return "skipping";
    }

    @Override
    public String title() {
        return "Skipping: frame time with and without each skip";
    }

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        int size = run.profile().quick() ? 128 : 512;
        Orbit orbit = run.orbit();
        List<BenchTransferFunction> tfs = BenchTransferFunction.thesis();
        Table csv = new Table(
                "dataset", "tf", "arm", "median_ms", "q1_ms", "q3_ms", "samples_per_frame", "speedup_over_none");
        Table summary = new Table("dataset", "TF", "none ms", "leaps ms", "termination ms", "all ms", "all / none");
        Table idle = new Table("dataset", "unchanged frame ms", "TF edit frame ms", "full frame ms");
        DefaultCategoryDataset chart = new DefaultCategoryDataset();
        List<Double> sparseSpeedups = new ArrayList<>();
        Table empty = new Table("dataset", "TF 1 frame ms", "empty frame ms", "empty / full");
        double worstEmpty = 0;
        for (Dataset dataset : run.datasets().real(BenchDatasets.REAL)) {
            run.log("skipping: " + dataset.name() + ", " + size + "², " + tfs.size() + " TFs");
            double[][] medians = new double[tfs.size()][];
            run.onGl(gl -> {
                GpuScene scene = GpuScene.upload(gl, dataset.volume(), false);
                try {
                    for (int t = 0; t < tfs.size(); t++) {
                        BenchTransferFunction tf = tfs.get(t);
                        RenderSettings base =
                                tf.applyTo(RenderSettings.builder(size, size)).build();
                        List<Arm> arms = List.of(
                                new Arm(
                                        "none",
                                        scene.renderer(),
                                        base.toBuilder()
                                                .skipEmptySpace(false)
                                                .ertThreshold(1)
                                                .build()),
                                new Arm(
                                        "leaps",
                                        scene.renderer(),
                                        base.toBuilder().ertThreshold(1).build()),
                                new Arm(
                                        "termination",
                                        scene.renderer(),
                                        base.toBuilder().skipEmptySpace(false).build()),
                                new Arm("all", scene.renderer(), base),
                                new Arm(
                                        "empty",
                                        scene.renderer(),
                                        base.toBuilder()
                                                .transferFunction1D(TRANSPARENT)
                                                .build()));
                        List<Measurement> ms = run.sampler().measure(gl, orbit, arms);
                        medians[t] = new double[ms.size()];
                        for (int a = 0; a < ms.size(); a++) {
                            Measurement m = ms.get(a);
                            medians[t][a] = m.spread().median();
                            csv.row(
                                    dataset.name(),
                                    tf.id(),
                                    m.arm().label(),
                                    m.spread().median(),
                                    m.spread().q1(),
                                    m.spread().q3(),
                                    m.meanSamples(),
                                    medians[t][0] / medians[t][a]);
                        }
                    }
                    idle.row(
                            dataset.name(),
                            Formats.fixed(idleFrame(gl, scene, tfs.get(0), size, false), 2),
                            Formats.fixed(idleFrame(gl, scene, tfs.get(0), size, true), 1),
                            Formats.fixed(medians[0][3], 1));
                } finally {
                    scene.dispose(gl);
                }
                return null;
            });
            double emptyShare = medians[0][4] / medians[0][3];
            worstEmpty = Math.max(worstEmpty, emptyShare);
            empty.row(
                    dataset.name(),
                    Formats.fixed(medians[0][3], 1),
                    Formats.fixed(medians[0][4], 2),
                    Formats.fixed(100 * emptyShare, 1) + "%");
            for (int t = 0; t < tfs.size(); t++) {
                double[] m = medians[t];
                double speedup = m[0] / m[3];
                summary.row(
                        dataset.name(),
                        tfs.get(t).title(),
                        Formats.fixed(m[0], 1),
                        Formats.fixed(m[1], 1),
                        Formats.fixed(m[2], 1),
                        Formats.fixed(m[3], 1),
                        Formats.fixed(speedup, 2) + "×");
                chart.addValue(speedup, tfs.get(t).title(), dataset.name());
                if (SPARSE.contains(dataset.name())) sparseSpeedups.add(speedup);
            }
        }
        if (sparseSpeedups.isEmpty()) {
            report.paragraph(
                    "No sparse dataset could be read, so the study did not run (see the skipped datasets above).");
            return;
        }
        double geometricMean = Math.exp(
                sparseSpeedups.stream().mapToDouble(Math::log).average().orElse(0));
        report.paragraph(
                "Front-to-back at " + size + "×" + size + ", step " + RenderSettings.DEFAULT_STEP + " voxel, over "
                        + orbit.size() + " orbit positions × " + run.profile().repetitions()
                        + " repetition(s), arms interleaved. "
                        + "none: no leaps, no termination; leaps: empty-space skipping alone; termination: early ray termination "
                        + "at " + RenderSettings.DEFAULT_ERT_THRESHOLD
                        + " alone; all: both (the renderer's default). Medians of "
                        + "all frames. On the sparse datasets (engine, bunny, VHF head) all skips together are "
                        + Formats.fixed(geometricMean, 2) + "× faster than none (geometric mean over dataset × TF).");
        report.summary(summary);
        report.check(
                "all skips at least 3x faster than none on the sparse data (geometric mean)",
                geometricMean >= 3,
                Formats.fixed(geometricMean, 2) + "×");
        report.paragraph(
                "An empty frame: the same orbit with a fully transparent TF, which the ray pass draws on no pixel "
                        + "(it is restricted to the screen footprint of the occupied blocks), against TF 1's frame with every skip.");
        report.table(empty);
        report.check(
                "an empty frame costs at most 5% of TF 1's frame",
                worstEmpty <= 0.05, Formats.fixed(100 * worstEmpty, 1) + "% at most");
        report.paragraph(
                "Pass and upload skipping, TF 1: an unchanged frame runs no pass; a TF edit uploads the TF and "
                        + "the occupancy and runs the ray pass; a full frame renders everything.");
        report.table(idle);
        report.csv("results.csv", csv);
        report.figure(
                "speedup.png",
                Charts.bars(
                        "All skips against none, front-to-back, " + size + "×" + size,
                        "dataset",
                        "speed-up (×)",
                        chart),
                "Speed-up of all skips over none, per dataset and TF");
    }

    /** Milliseconds of a frame after nothing changed, or after a TF edit, to glFinish; the median of five. */
    private static double idleFrame(
            com.jogamp.opengl.GL3ES3 gl, GpuScene scene, BenchTransferFunction tf, int size, boolean edit) {
        RenderSettings s = tf.applyTo(RenderSettings.builder(size, size)).build();
        double[] ms = new double[5];
        for (int i = 0; i < ms.length; i++) {
            scene.renderer().render(gl, s);
            gl.glFinish();
            // an edit: the same TF with one texel's opacity nudged, so that the table differs
            RenderSettings next =
                    edit ? s.toBuilder().transferFunction1D(nudged(s, i)).build() : s;
            long t0 = System.nanoTime();
            scene.renderer().render(gl, next);
            gl.glFinish();
            ms[i] = (System.nanoTime() - t0) / 1e6;
        }
        return Spread.of(ms).median();
    }

    private static tiger.tf.TransferFunctionImage nudged(RenderSettings s, int i) {
        tiger.tf.TransferFunctionImage tf = s.transferFunction1D();
        float[] t = tf.texels();
        t[4 * (i % tf.width()) + 3] = Math.min(1, t[4 * (i % tf.width()) + 3] + 1e-3f);
        return tiger.tf.TransferFunctionImage.fromRgba(tf.width(), tf.height(), t);
    }
}
