package tiger.bench;

import com.jogamp.opengl.GL3ES3;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import tiger.core.TextureFormat;
import tiger.render.RenderSettings;
import tiger.render.VolumeTexture;

/**
 * Study 3, scaling: frame time against the image's pixels and against the samples per ray, and texture memory
 * against the volume's voxels, each with its fitted log-log slope. A ray caster's work is linear in both pixels
 * and samples (slope 1); a slope below 1 shows a fixed cost per frame that small frames do not amortize, above 1
 * a cache that large frames overrun. Front-to-back with TF 1, as the viewer renders by default.
 */
final class ScalingStudy implements Study {
    @Override
    public String name() {
        return "scaling";
    }

    @Override
    public String title() {
        return "Study 3: scaling with pixels, samples and volume size";
    }

    /** One dataset's frame times along one axis. */
    private record Curve(String dataset, double[] x, double[] ms) {}

    /** What one texture upload took. */
    private record Upload(TextureFormat format, long bytes, double ms) {}

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        boolean quick = run.profile().quick();
        int[] sizes = quick ? new int[] {128, 256, 512} : new int[] {128, 256, 512, 768, 1024};
        double[] steps = quick ? new double[] {2, 1, 0.5} : new double[] {4, 2, 1, 0.5, 0.25, 0.125};
        int stepSize = quick ? 128 : 256;
        BenchTransferFunction tf = BenchTransferFunction.thesis().get(0);
        Orbit orbit = run.orbit();
        Table csv = new Table(
                "dataset",
                "axis",
                "width",
                "height",
                "step_voxels",
                "pixels",
                "samples_per_ray",
                "median_ms",
                "q1_ms",
                "q3_ms");
        List<Curve> byPixels = new ArrayList<>(), bySamples = new ArrayList<>();
        for (Dataset dataset : run.datasets().real(quick ? List.of("engine") : List.of("engine", "cthead"))) {
            run.log("scaling: " + dataset.name() + " at " + sizes.length + " image sizes and " + steps.length
                    + " steps");
            run.onGl(gl -> {
                GpuScene scene = GpuScene.upload(gl, dataset.volume(), false);
                try {
                    double[] pixels = new double[sizes.length], pixelMs = new double[sizes.length];
                    for (int i = 0; i < sizes.length; i++) {
                        Measurement m = measure(run, gl, scene, tf, orbit, sizes[i], RenderSettings.DEFAULT_STEP);
                        pixels[i] = (double) sizes[i] * sizes[i];
                        pixelMs[i] = m.spread().median();
                        row(csv, dataset, "pixels", m);
                    }
                    byPixels.add(new Curve(dataset.name(), pixels, pixelMs));
                    double[] samples = new double[steps.length], sampleMs = new double[steps.length];
                    for (int i = 0; i < steps.length; i++) {
                        Measurement m = measure(run, gl, scene, tf, orbit, stepSize, steps[i]);
                        samples[i] = m.samplesPerRay();
                        sampleMs[i] = m.spread().median();
                        row(csv, dataset, "samples", m);
                    }
                    bySamples.add(new Curve(dataset.name(), samples, sampleMs));
                    return null;
                } finally {
                    scene.dispose(gl);
                }
            });
        }
        report.paragraph("Front-to-back, " + tf.title() + ", over " + orbit.size() + " orbit positions × "
                + run.profile().repetitions() + " repetition(s). Pixels: images " + sizes[0] + "² to "
                + sizes[sizes.length - 1] + "² at step " + RenderSettings.DEFAULT_STEP + "; samples: steps "
                + steps[0] + " to " + steps[steps.length - 1] + " voxels at " + stepSize + "², samples per ray "
                + "averaged over every pixel's ray (those that miss the volume count 0).");
        Table slopes = new Table("relation", "dataset", "log-log slope", "r²");
        if (!byPixels.isEmpty()) {
            curveFigure(
                    report,
                    slopes,
                    byPixels,
                    "pixels",
                    "frame time against image pixels",
                    "image pixels (W·H)",
                    "median frame time (ms)");
            curveFigure(
                    report,
                    slopes,
                    bySamples,
                    "samples",
                    "frame time against samples per ray",
                    "samples per ray (mean over all pixels)",
                    "median frame time (ms)");
        }
        memory(run, report, slopes);
        report.summary(slopes);
        report.csv("frames.csv", csv);
    }

    private static Measurement measure(
            BenchRun run, GL3ES3 gl, GpuScene scene, BenchTransferFunction tf, Orbit orbit, int size, double step) {
        RenderSettings settings =
                tf.applyTo(RenderSettings.builder(size, size)).step(step).build();
        return run.sampler().measure(gl, orbit, new Arm(size + "² step " + step, scene.renderer(), settings));
    }

    private static void row(Table csv, Dataset dataset, String axis, Measurement m) {
        RenderSettings s = m.arm().settings();
        Spread spread = m.spread();
        csv.row(
                dataset.name(),
                axis,
                s.width(),
                s.height(),
                s.step(),
                s.width() * s.height(),
                m.samplesPerRay(),
                spread.median(),
                spread.q1(),
                spread.q3());
    }

    private static void curveFigure(
            StudyReport report, Table slopes, List<Curve> curves, String id, String title, String xLabel, String yLabel)
            throws IOException {
        XYSeriesCollection measured = new XYSeriesCollection(), fits = new XYSeriesCollection();
        for (Curve c : curves) {
            PowerLawFit fit = PowerLawFit.of(c.x, c.ms);
            slopes.row(title, c.dataset, Formats.fixed(fit.exponent(), 2), Formats.fixed(fit.r2(), 3));
            measured.addSeries(series(c.dataset, c.x, c.ms));
            fits.addSeries(fitSeries(c.dataset, fit, c.x));
        }
        report.figure(
                id + ".png",
                Charts.scaling("Tiger DVR: " + title, xLabel, yLabel, measured, fits),
                title + " (log-log; dashed: fitted power law, slope in the legend)");
    }

    /**
     * Texture bytes and upload time of every dataset, 8-bit data also as R8; memory per texture format (a line of
     * slope 1 each, offset by the bytes per texel), upload time against bytes over all uploads.
     */
    private static void memory(BenchRun run, StudyReport report, Table slopes) throws Exception {
        List<Dataset> datasets = new ArrayList<>(run.datasets().real(BenchDatasets.REAL));
        datasets.add(run.datasets().marschnerLobb());
        Table table = new Table("dataset", "voxels", "voxel type", "texture format", "texture MiB", "upload ms");
        Table csv = new Table("dataset", "voxels", "voxel_type", "texture_format", "texture_bytes", "upload_ms");
        Map<TextureFormat, XYSeries> byFormat = new TreeMap<>();
        List<double[]> uploads = new ArrayList<>();
        for (Dataset dataset : datasets) {
            for (boolean r8 :
                    dataset.volume().type().bytes() == 1 ? new boolean[] {false, true} : new boolean[] {false}) {
                Upload upload = run.onGl(gl -> {
                    VolumeTexture texture = new VolumeTexture(dataset.volume(), r8);
                    try {
                        long start = System.nanoTime();
                        texture.upload(gl);
                        gl.glFinish();
                        return new Upload(texture.format(), texture.byteSize(), (System.nanoTime() - start) / 1e6);
                    } finally {
                        texture.dispose(gl);
                    }
                });
                long voxels = dataset.volume().voxelCount();
                table.row(
                        dataset.name(),
                        voxels,
                        dataset.volume().type().label(),
                        upload.format(),
                        Formats.mebibytes(upload.bytes()),
                        Formats.fixed(upload.ms(), 0));
                csv.row(
                        dataset.name(),
                        voxels,
                        dataset.volume().type().label(),
                        upload.format(),
                        upload.bytes(),
                        upload.ms());
                byFormat.computeIfAbsent(upload.format(), f -> new XYSeries(f + " texture", true))
                        .add(voxels, upload.bytes() / (1024.0 * 1024.0));
                uploads.add(new double[] {upload.bytes(), upload.ms()});
            }
        }
        XYSeriesCollection measured = new XYSeriesCollection(), fits = new XYSeriesCollection();
        for (XYSeries s : byFormat.values()) {
            measured.addSeries(s);
            if (s.getItemCount() < 2) continue;
            double[] x = new double[s.getItemCount()], y = new double[s.getItemCount()];
            for (int i = 0; i < x.length; i++) {
                x[i] = s.getX(i).doubleValue();
                y[i] = s.getY(i).doubleValue();
            }
            PowerLawFit fit = PowerLawFit.of(x, y);
            slopes.row(
                    "texture memory against voxels",
                    s.getKey(),
                    Formats.fixed(fit.exponent(), 2),
                    Formats.fixed(fit.r2(), 3));
            fits.addSeries(fitSeries(s.getKey().toString(), fit, x));
        }
        PowerLawFit uploadFit = PowerLawFit.of(
                uploads.stream().mapToDouble(u -> u[0]).toArray(),
                uploads.stream().mapToDouble(u -> u[1]).toArray());
        slopes.row(
                "texture upload time against bytes",
                "all",
                Formats.fixed(uploadFit.exponent(), 2),
                Formats.fixed(uploadFit.r2(), 3));
        report.heading("Texture memory");
        report.paragraph("What VolumeTexture allocates for each dataset (16-bit data as R16, float as R32F, 8-bit data "
                + "as R16 by default and as R8 when asked), and the upload time including glFinish. Memory is voxels "
                + "× bytes per texel, so each format's line has slope 1; the upload time's slope says whether "
                + "uploading costs in proportion to the bytes.");
        report.table(table);
        report.csv("memory.csv", csv);
        report.figure(
                "memory.png",
                Charts.scaling(
                        "Tiger DVR: texture memory against volume size",
                        "voxels",
                        "texture memory (MiB)",
                        measured,
                        fits),
                "Texture memory against voxels per texture format (log-log; dashed: fitted power law where a format "
                        + "has two datasets or more)");
    }

    private static XYSeries series(String name, double[] x, double[] y) {
        XYSeries s = new XYSeries(name, true);
        for (int i = 0; i < x.length; i++) s.add(x[i], y[i]);
        return s;
    }

    private static XYSeries fitSeries(String name, PowerLawFit fit, double[] x) {
        double lo = Arrays.stream(x).min().orElseThrow(),
                hi = Arrays.stream(x).max().orElseThrow();
        XYSeries s = new XYSeries(name + " fit, slope " + Formats.fixed(fit.exponent(), 2), true);
        s.add(lo, fit.at(lo));
        s.add(hi, fit.at(hi));
        return s;
    }
}
