package tiger.bench;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import tiger.render.Classification;
import tiger.render.CompositingMode;
import tiger.render.GradientSource;
import tiger.render.ReferenceRenderer;
import tiger.render.RenderSettings;
import tiger.volume.GradientVolume;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * Study 2, run time against error: each scheme on the Marschner–Lobb signal and on real data with the thesis's four
 * TFs, sweeping the step and, one at a time from full precision, the precision choices the renderer offers (jitter,
 * an 8-bit texture, a precomputed gradient for the 2D TF) and pre-integrated classification for the 1D TFs. The error is against the CPU reference at step 1/16 voxel with the same
 * scheme and TF (docs/rendering.md section 6: the error against the continuous integral). That reference costs
 * seconds per image on two cores, so this study renders small images. It checks that the error falls as the
 * step shrinks, plots frame time against error with each case's Pareto front, and recommends the cheapest
 * setting within {@value #TARGET_RMSE}/255 RMSE on every dataset.
 */
final class ErrorStudy implements Study {
    private static final double[] STEPS = {2, 1, 0.5, 0.25, 0.125};
    private static final double REFERENCE_STEP = 1.0 / 16;
    private static final double TARGET_RMSE = 1.0;
    /** A halving of the step may leave the error flat at a floor (8-bit quantization), up to this. */
    private static final double RISE_TOLERANCE = 0.1, RISE_TOLERANCE_SHARE = 0.05;
    /** Pareto labels closer than these factors (in time, in error) to the last label are left out. */
    private static final double LABEL_GAP_MS = 1.2, LABEL_GAP_ERROR = 1.5;

    private static final CompositingMode[] SCHEMES = {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT};

    /** The precision choices, each changed alone from the first. */
    private enum Precision {
        FULL("full", "full-precision texture, gradient in the shader, no jitter"),
        JITTER("jitter", "jitter on"),
        EIGHT_BIT("8-bit", "8-bit texture"),
        PRECOMPUTED("precomputed", "precomputed gradient texture"),
        PREINTEGRATED("preintegrated", "pre-integrated classification");
        final String id, description;

        Precision(String id, String description) {
            this.id = id;
            this.description = description;
        }

        boolean appliesTo(BenchTransferFunction tf) {
            return this == PRECOMPUTED ? tf.twoD() : this != PREINTEGRATED || !tf.twoD();
        }
    }

    /** One point of the sweep: what is rendered, apart from the dataset and camera. */
    private record Configuration(BenchTransferFunction tf, CompositingMode scheme, Precision precision, double step) {
        RenderSettings settings(int size, ValueRange range) {
            return tf.applyTo(RenderSettings.builder(size, size))
                    .mode(scheme)
                    .step(step)
                    .valueRange(range)
                    .jitter(precision == Precision.JITTER)
                    .gradientSource(
                            precision == Precision.PRECOMPUTED ? GradientSource.PRECOMPUTED : GradientSource.SHADER)
                    .classification(
                            precision == Precision.PREINTEGRATED
                                    ? Classification.PREINTEGRATED
                                    : Classification.MIDPOINT)
                    .build();
        }

        /** The configuration across datasets, as the recommendation compares them. */
        String label() {
            return scheme.cliName() + " step " + step + " " + precision.id;
        }
    }

    /** One configuration's outcome on one dataset. */
    private record Result(String dataset, Configuration c, Spread ms, double samplesPerRay, ImageError error) {}

    @Override
    public String name() {
        return "error";
    }

    @Override
    public String title() {
        return "Study 2: run time against error";
    }

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        boolean quick = run.profile().quick();
        int size = quick ? 64 : 128;
        Orbit orbit = Orbit.ring(quick ? 1 : 2);
        List<BenchTransferFunction> tfs = BenchTransferFunction.thesis();
        List<Dataset> datasets = new ArrayList<>(List.of(run.datasets().marschnerLobb()));
        datasets.addAll(run.datasets().real(quick ? List.of("engine") : List.of("engine", "cthead")));

        List<Result> results = new ArrayList<>();
        for (Dataset dataset : datasets) results.addAll(sweep(run, dataset, tfs, orbit, size));
        report.paragraph("Images of " + size + "×" + size + " (small, because the CPU reference at step 1/16 takes "
                + "seconds per image), " + orbit.size() + " camera position(s) for the error and the timing, "
                + run.profile().repetitions() + " repetition(s). TFs: "
                + tfs.get(0).title() + ", " + tfs.get(1).title()
                + ", " + tfs.get(2).title() + ", " + tfs.get(3).title()
                + ". Precision choices, each alone from the first: "
                + String.join(
                        "; ",
                        Arrays.stream(Precision.values())
                                .map(p -> p.id + " = " + p.description)
                                .toList())
                + " (the 8-bit texture is R8 of the data itself for 8-bit data and of its values quantized to 256 "
                + "levels otherwise). Error: RMSE and maximum in 1/255 against the CPU reference of the same scheme "
                + "and TF at step 1/16 voxel without jitter, over all pixels of all positions.");
        writeTables(report, results);
        checkErrorFalls(report, results);
        recommend(report, results, tfs);
        for (Dataset dataset : datasets) {
            for (BenchTransferFunction tf : tfs) paretoFigure(report, results, dataset.name(), tf, size);
        }
    }

    /** Every configuration on {@code dataset}: the references first (CPU), then the timed and compared frames. */
    private static List<Result> sweep(
            BenchRun run, Dataset dataset, List<BenchTransferFunction> tfs, Orbit orbit, int size) throws Exception {
        ValueRange range = ValueRange.of(dataset.volume());
        Map<String, BufferedImage> references = references(run, dataset, range, tfs, orbit, size);
        GradientVolume gradients = GradientVolume.compute(dataset.volume(), range);
        run.log("error: " + dataset.name() + " timing and error of " + STEPS.length + " steps × precisions");
        return run.onGl(gl -> {
            GpuScene full = GpuScene.upload(gl, dataset.volume(), false);
            GpuScene eightBit = GpuScene.upload(gl, eightBit(dataset.volume()), true);
            try {
                full.renderer().setGradients(gl, gradients);
                List<Result> results = new ArrayList<>();
                for (BenchTransferFunction tf : tfs) {
                    for (CompositingMode scheme : SCHEMES) {
                        for (Precision precision : Precision.values()) {
                            if (!precision.appliesTo(tf)) continue;
                            for (double step : STEPS) {
                                Configuration c = new Configuration(tf, scheme, precision, step);
                                GpuScene scene = precision == Precision.EIGHT_BIT ? eightBit : full;
                                results.add(measure(
                                        run, gl, dataset, scene, c, c.settings(size, range), orbit, references));
                            }
                        }
                    }
                }
                return results;
            } finally {
                full.dispose(gl);
                eightBit.dispose(gl);
            }
        });
    }

    /** Times {@code c} over the orbit, then renders it once per position and compares with the reference. */
    private static Result measure(
            BenchRun run,
            GL3ES3 gl,
            Dataset dataset,
            GpuScene scene,
            Configuration c,
            RenderSettings settings,
            Orbit orbit,
            Map<String, BufferedImage> references) {
        Measurement m = run.sampler().measure(gl, orbit, new Arm(c.label(), scene.renderer(), settings));
        List<ImageError> errors = new ArrayList<>();
        for (int p = 0; p < orbit.size(); p++) {
            scene.renderer()
                    .render(gl, settings.toBuilder().camera(orbit.camera(p)).build());
            errors.add(ImageError.between(scene.renderer().image(gl), references.get(key(c.tf(), c.scheme(), p))));
        }
        return new Result(dataset.name(), c, m.spread(), m.samplesPerRay(), ImageError.pooled(errors));
    }

    private static Map<String, BufferedImage> references(
            BenchRun run, Dataset dataset, ValueRange range, List<BenchTransferFunction> tfs, Orbit orbit, int size) {
        ReferenceRenderer reference = new ReferenceRenderer(dataset.volume());
        Map<String, BufferedImage> images = new HashMap<>();
        long start = System.nanoTime();
        for (BenchTransferFunction tf : tfs) {
            for (CompositingMode scheme : SCHEMES) {
                for (int p = 0; p < orbit.size(); p++) {
                    RenderSettings settings = tf.applyTo(RenderSettings.builder(size, size))
                            .mode(scheme)
                            .step(REFERENCE_STEP)
                            .valueRange(range)
                            .camera(orbit.camera(p))
                            .build();
                    images.put(key(tf, scheme, p), reference.render(settings).toImage());
                }
            }
        }
        run.log("error: " + dataset.name() + " " + images.size() + " CPU references at step 1/16 in "
                + Formats.fixed((System.nanoTime() - start) / 1e9, 1) + " s");
        return images;
    }

    private static String key(BenchTransferFunction tf, CompositingMode scheme, int position) {
        return tf.id() + " " + scheme.cliName() + " " + position;
    }

    private static Volume eightBit(Volume volume) {
        return volume.type().bytes() == 1 ? volume : EightBitVolume.of(volume);
    }

    private static void writeTables(StudyReport report, List<Result> results) throws IOException {
        Table csv = new Table(
                "dataset",
                "tf",
                "scheme",
                "precision",
                "step_voxels",
                "median_ms",
                "q1_ms",
                "q3_ms",
                "samples_per_ray",
                "rmse_255",
                "max_255");
        for (Result r : results) {
            csv.row(
                    r.dataset,
                    r.c.tf().id(),
                    r.c.scheme().cliName(),
                    r.c.precision().id,
                    r.c.step(),
                    r.ms.median(),
                    r.ms.q1(),
                    r.ms.q3(),
                    r.samplesPerRay,
                    r.error.rmse(),
                    r.error.max());
        }
        report.csv("results.csv", csv);
    }

    /** Series of one dataset, TF, scheme and precision (the key, in that order), from the coarsest step to the finest. */
    private static Map<List<String>, List<Result>> series(List<Result> results) {
        Map<List<String>, List<Result>> series = new LinkedHashMap<>();
        for (Result r : results) {
            series.computeIfAbsent(
                            List.of(r.dataset, r.c.tf().id(), r.c.scheme().cliName(), r.c.precision().id),
                            k -> new ArrayList<>())
                    .add(r);
        }
        series.values()
                .forEach(s -> s.sort(
                        Comparator.comparingDouble((Result r) -> r.c.step()).reversed()));
        return series;
    }

    /**
     * The check: in every series the RMSE at the finest step is below that at the coarsest, and no halving of the
     * step raises it by more than the tolerance (it may stay flat where another error dominates).
     */
    private static void checkErrorFalls(StudyReport report, List<Result> results) {
        Table table = new Table(headerWithSteps());
        List<String> failures = new ArrayList<>();
        Map<List<String>, List<Result>> series = series(results);
        for (Map.Entry<List<String>, List<Result>> e : series.entrySet()) {
            List<Result> s = e.getValue();
            boolean falls = s.get(s.size() - 1).error.rmse() < s.get(0).error.rmse();
            for (int i = 1; i < s.size(); i++) {
                double before = s.get(i - 1).error.rmse(),
                        after = s.get(i).error.rmse();
                falls &= after <= before + Math.max(RISE_TOLERANCE, RISE_TOLERANCE_SHARE * before);
            }
            if (!falls) failures.add(String.join(" ", e.getKey()));
            List<Object> row = new ArrayList<>(e.getKey());
            s.forEach(r -> row.add(Formats.fixed(r.error.rmse(), 2)));
            row.add(falls ? "yes" : "NO");
            table.row(row.toArray());
        }
        report.heading("RMSE (1/255) against the step");
        report.table(table);
        report.check(
                "error falls as the step shrinks",
                failures.isEmpty(),
                failures.isEmpty()
                        ? "in all " + series.size() + " series, RMSE at step " + STEPS[STEPS.length - 1]
                                + " is below that at step " + STEPS[0] + " and no halving raises it by more than "
                                + RISE_TOLERANCE + "/255 or " + Formats.fixed(100 * RISE_TOLERANCE_SHARE, 0) + "%"
                        : "not in " + failures.size() + " series: " + String.join("; ", failures));
    }

    private static String[] headerWithSteps() {
        List<String> h = new ArrayList<>(List.of("dataset", "TF", "scheme", "precision"));
        for (double step : STEPS) h.add("step " + step);
        h.add("falls");
        return h.toArray(String[]::new);
    }

    /**
     * Per TF, the configuration (scheme, precision, step) whose worst RMSE over the datasets meets the target at
     * the least total median frame time; the contract's default setting beside it.
     */
    private static void recommend(StudyReport report, List<Result> results, List<BenchTransferFunction> tfs) {
        Table table = new Table("TF", "setting", "worst RMSE (1/255)", "worst max (1/255)", "sum of median ms");
        long datasets = results.stream().map(Result::dataset).distinct().count();
        for (BenchTransferFunction tf : tfs) {
            Map<String, List<Result>> byConfiguration = new LinkedHashMap<>();
            results.stream()
                    .filter(r -> r.c.tf() == tf)
                    .forEach(r -> byConfiguration
                            .computeIfAbsent(r.c.label(), k -> new ArrayList<>())
                            .add(r));
            byConfiguration.values().removeIf(rs -> rs.size() != datasets);
            String best = byConfiguration.entrySet().stream()
                    .filter(e -> worstRmse(e.getValue()) <= TARGET_RMSE)
                    .min(Comparator.comparingDouble(e -> totalMs(e.getValue())))
                    .or(() -> byConfiguration.entrySet().stream()
                            .min(Comparator.comparingDouble(e -> worstRmse(e.getValue()))))
                    .map(Map.Entry::getKey)
                    .orElseThrow();
            String defaults = new Configuration(
                            tf, CompositingMode.FRONT_TO_BACK, Precision.FULL, RenderSettings.DEFAULT_STEP)
                    .label();
            for (String configuration : best.equals(defaults) ? List.of(best) : List.of(best, defaults)) {
                List<Result> rs = byConfiguration.get(configuration);
                String label = configuration
                        + (configuration.equals(best) ? " (recommended)" : "")
                        + (configuration.equals(defaults) ? " (default)" : "");
                table.row(
                        tf.title(),
                        label,
                        Formats.fixed(worstRmse(rs), 2),
                        rs.stream().mapToInt(r -> r.error.max()).max().orElseThrow(),
                        Formats.fixed(totalMs(rs), 1));
            }
        }
        report.heading("Recommended settings");
        report.paragraph("The cheapest setting whose RMSE stays within " + TARGET_RMSE + "/255 on every dataset "
                + "(or, if none does, the most accurate), by the sum of its median frame times over the datasets.");
        report.summary(table);
    }

    private static double worstRmse(List<Result> rs) {
        return rs.stream().mapToDouble(r -> r.error.rmse()).max().orElseThrow();
    }

    private static double totalMs(List<Result> rs) {
        return rs.stream().mapToDouble(r -> r.ms.median()).sum();
    }

    private static void paretoFigure(
            StudyReport report, List<Result> results, String dataset, BenchTransferFunction tf, int size)
            throws IOException {
        List<Result> rs = results.stream()
                .filter(r -> r.dataset.equals(dataset) && r.c.tf() == tf)
                .toList();
        if (rs.isEmpty()) return;
        XYSeriesCollection points = new XYSeriesCollection();
        for (Precision precision : Precision.values()) {
            XYSeries s = new XYSeries(precision.description, false);
            rs.stream().filter(r -> r.c.precision() == precision).forEach(r -> s.add(r.ms.median(), r.error.rmse()));
            if (s.getItemCount() > 0) points.addSeries(s);
        }
        XYSeries front = new XYSeries("Pareto front (no setting both faster and more accurate)", false);
        List<String> labels = new ArrayList<>();
        double best = Double.POSITIVE_INFINITY, labelledMs = 0, labelledRmse = 0;
        for (Result r : rs.stream()
                .sorted(Comparator.comparingDouble((Result r) -> r.ms.median()))
                .toList()) {
            if (r.error.rmse() < best) {
                best = r.error.rmse();
                front.add(r.ms.median(), r.error.rmse());
                // a label only where it cannot overlap the last one: 20% further in time or 50% lower in error
                boolean apart =
                        r.ms.median() > LABEL_GAP_MS * labelledMs || r.error.rmse() * LABEL_GAP_ERROR < labelledRmse;
                String pre = r.c.precision() == Precision.PREINTEGRATED ? " pre" : "";
                labels.add(apart ? r.c.scheme().cliName() + " " + r.c.step() + pre : "");
                if (apart) {
                    labelledMs = r.ms.median();
                    labelledRmse = r.error.rmse();
                }
            }
        }
        report.figure(
                "pareto-" + dataset + "-" + tf.id() + ".png",
                Charts.pareto(
                        "Frame time against error: " + dataset + ", " + tf.title() + ", " + size + "×" + size,
                        "median frame time (ms)",
                        "RMSE vs reference at step 1/16 (1/255)",
                        points,
                        front,
                        labels),
                dataset + ", " + tf.title() + ": every scheme × step × precision; the front's points are labelled "
                        + "with scheme and step (voxels), \"pre\" where pre-integrated");
    }
}
