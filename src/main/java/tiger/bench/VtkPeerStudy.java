package tiger.bench;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import tiger.math.Camera;
import tiger.math.Rgba;
import tiger.render.CompositingMode;
import tiger.render.RenderSettings;
import tiger.tf.TransferFunctionImage;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * The peer comparison of issue 7: Tiger DVR's composite frame (front-to-back, 512², step 0.5 voxel) against VTK's
 * {@code vtkGPUVolumeRayCastMapper} on the same Mesa and its {@code vtkFixedPointVolumeRayCastMapper} on the CPU,
 * on the same raw file, TF, step, image size and camera orbit, in one run: Tiger in this JVM, VTK through
 * {@code peers/bench_vtk.py} of the shared folder, run by a Python that has VTK from PyPI. That Python is
 * {@code -Dtiger.vtk.python}, else {@code $TIGER_VTK_PYTHON}, else {@value #DEFAULT_PYTHON}
 * ({@code bench/peer_vtk.sh} makes it); without it the study is skipped with a message.
 * <p>
 * Both sides are timed by the wall clock to {@code glFinish} (VTK: {@code Render} then
 * {@code WaitForCompletion}), so the ratios compare like with like. The three renderers run in rounds (the
 * profile's repetitions), every other round in reverse order, since a shared machine drifts between the
 * processes; the table gives the medians over all rounds and the ratio of each round. The TF goes to VTK as Tiger's baked table,
 * one point per texel centre over the same value range, with VTK's opacity unit distance at one voxel as the
 * contract's {@code α} is per reference step: the same function up to VTK's own sampling and compositing.
 */
final class VtkPeerStudy implements Study {
    private static final String DEFAULT_PYTHON = "/tmp/vtkvenv/bin/python";
    private static final int SIZE = 512;
    private static final double STEP = 0.5;
    private static final long PEER_TIMEOUT_MINUTES = 10;
    private static final String[] MAPPERS = {"gpu", "fixed"};

    @Override
    public String name() {
        return "vtk";
    }

    @Override
    public String title() {
        return "Peer: VTK's GPU and fixed-point CPU volume mappers";
    }

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        Path shared = Path.of(System.getProperty("tiger.shared", "../shared"));
        Path script = shared.resolve("peers/bench_vtk.py");
        Path python = Path.of(Optional.ofNullable(System.getProperty("tiger.vtk.python"))
                .or(() -> Optional.ofNullable(System.getenv("TIGER_VTK_PYTHON")))
                .orElse(DEFAULT_PYTHON));
        Optional<Dataset> engine = run.datasets().real("engine");
        String missing = !Files.isExecutable(python)
                ? "no Python at " + python + " (run bench/peer_vtk.sh, or set "
                        + "-Dtiger.vtk.python / TIGER_VTK_PYTHON to a Python with VTK)"
                : !Files.isRegularFile(script)
                        ? "no " + script.toAbsolutePath().normalize()
                        : engine.isEmpty() ? "the engine dataset is missing" : null;
        if (missing != null) {
            run.log("vtk: skipped, " + missing);
            report.paragraph("Skipped: " + missing + ".");
            return;
        }
        Dataset dataset = engine.get();
        int frames = run.profile().quick() ? 3 : 10, warmUp = run.profile().quick() ? 1 : 2;
        int rounds = run.profile().repetitions();
        Orbit orbit = Orbit.ring(frames);
        ValueRange range = ValueRange.of(dataset.volume());
        List<BenchTransferFunction> tfs = BenchTransferFunction.thesis().subList(0, 2);
        Table summary = new Table(
                "TF",
                "Tiger DVR ms",
                "VTK GPU ms",
                "VTK fixed-point ms",
                "VTK GPU ÷ Tiger",
                "VTK fixed ÷ Tiger",
                "VTK fixed ÷ Tiger per round",
                "Tiger faster than both");
        Table csv = new Table("tf", "round", "renderer", "frame", "wall_ms");
        String peerMachine = "";
        for (BenchTransferFunction tf : tfs) {
            RenderSettings settings = tf.applyTo(RenderSettings.builder(SIZE, SIZE))
                    .mode(CompositingMode.FRONT_TO_BACK)
                    .step(STEP)
                    .valueRange(range)
                    .build();
            Path tfJson = report.file(tf.id() + ".json");
            Files.writeString(tfJson, vtkTransferFunction(tf.table()));
            // arm 0 is Tiger DVR, then one per VTK mapper; each round runs them all, in reverse order every other
            // round, so that drift of the machine during a round falls on both sides alike
            List<List<Double>> times = new ArrayList<>();
            for (int arm = 0; arm <= MAPPERS.length; arm++) times.add(new ArrayList<>());
            List<String> roundRatios = new ArrayList<>();
            boolean[] peerErrors = new boolean[MAPPERS.length + 1];
            for (int round = 0; round < rounds; round++) {
                double[] roundMedians = new double[MAPPERS.length + 1];
                for (int step = 0; step <= MAPPERS.length; step++) {
                    int arm = round % 2 == 0 ? step : MAPPERS.length - step;
                    List<Double> measured;
                    if (arm == 0) {
                        run.log("vtk: round " + (round + 1) + ", Tiger DVR, " + dataset.name() + ", " + tf.title());
                        measured = tiger(
                                run,
                                dataset,
                                settings,
                                orbit,
                                warmUp,
                                round == 0 ? report.file(tf.id() + "-tiger.png") : null);
                    } else {
                        String mapper = MAPPERS[arm - 1];
                        run.log("vtk: round " + (round + 1) + ", VTK " + mapper + " mapper, " + tf.title());
                        JsonObject result = runPeer(
                                python,
                                script,
                                dataset,
                                range,
                                tfJson,
                                mapper,
                                frames,
                                warmUp,
                                report.file(tf.id() + "-vtk-" + mapper + ".png"),
                                report.file(tf.id() + "-vtk-" + mapper + ".log"));
                        measured = result.getAsJsonArray("frame_ms").asList().stream()
                                .map(e -> e.getAsDouble())
                                .toList();
                        peerErrors[arm] |= !result.get("ok").getAsBoolean();
                        peerMachine = "VTK " + result.get("vtk_version").getAsString() + " on "
                                + result.get("gl_renderer").getAsString() + ", "
                                + result.get("gl_version").getAsString();
                    }
                    String renderer = arm == 0 ? "tiger" : "vtk-" + MAPPERS[arm - 1];
                    for (int f = 0; f < measured.size(); f++) csv.row(tf.id(), round + 1, renderer, f, measured.get(f));
                    times.get(arm).addAll(measured);
                    roundMedians[arm] = spread(measured).median();
                }
                roundRatios.add(Formats.fixed(roundMedians[MAPPERS.length] / roundMedians[0], 2));
            }
            Spread tiger = spread(times.get(0));
            List<String> cells = new ArrayList<>(List.of(tf.title(), describe(tiger)));
            List<Double> peers = new ArrayList<>();
            for (int arm = 1; arm <= MAPPERS.length; arm++) {
                Spread peer = spread(times.get(arm));
                peers.add(peer.median());
                cells.add(describe(peer) + (peerErrors[arm] ? " (VTK reported errors)" : ""));
            }
            peers.forEach(p -> cells.add(Formats.fixed(p / tiger.median(), 2)));
            cells.add(String.join(", ", roundRatios));
            cells.add(peers.stream().allMatch(p -> p > tiger.median()) ? "yes" : "no");
            summary.row(cells.toArray());
        }
        report.paragraph(
                "The " + dataset.name() + " raw file (" + dataset.volume() + "), composite, " + SIZE + "×" + SIZE
                        + ", step " + STEP + " voxel, TF over the volume's range " + range.lo() + "–" + range.hi()
                        + ", the "
                        + "contract's camera (elevation 20°, distance 3 × the largest extent, 30° field of view) over "
                        + frames + " azimuths 360/" + frames + "° apart after " + warmUp + " warm-up frame(s), in "
                        + rounds
                        + " round(s) of all three renderers, every other round in reverse order; " + peerMachine
                        + ". Times: wall clock to glFinish, median [min–max] over all rounds' frames. A ratio above 1: Tiger DVR is faster.");
        report.summary(summary);
        report.csv("frames.csv", csv);
        for (BenchTransferFunction tf : tfs) {
            report.image(tf.id() + "-tiger.png", "Tiger DVR, " + tf.title());
            for (String mapper : MAPPERS) {
                report.image(tf.id() + "-vtk-" + mapper + ".png", "VTK " + mapper + " mapper, " + tf.title());
            }
        }
    }

    /** Tiger DVR's frame times over the orbit, writing the first position's picture to {@code picture} if given. */
    private static List<Double> tiger(
            BenchRun run, Dataset dataset, RenderSettings settings, Orbit orbit, int warmUp, Path picture)
            throws Exception {
        return run.onGl(gl -> {
            GpuScene scene = GpuScene.upload(gl, dataset.volume(), false);
            try {
                Measurement m = new FrameSampler(run.clock(), warmUp, 1)
                        .measure(gl, orbit, new Arm("tiger", scene.renderer(), settings));
                if (picture != null) {
                    scene.renderer()
                            .render(
                                    gl,
                                    settings.toBuilder().camera(orbit.camera(0)).build());
                    ImageIO.write(scene.renderer().image(gl), "png", picture.toFile());
                }
                return m.frames().stream().map(f -> f.time().wallMs()).toList();
            } finally {
                scene.dispose(gl);
            }
        });
    }

    private static Spread spread(List<Double> ms) {
        return Spread.of(ms.stream().mapToDouble(Double::doubleValue).toArray());
    }

    private static String describe(Spread s) {
        return Formats.fixed(s.median(), 0) + " [" + Formats.fixed(s.min(), 0) + "–" + Formats.fixed(s.max(), 0) + "]";
    }

    /** bench_vtk's TF file: one colour and one opacity point per texel centre of the baked 1D table. */
    static String vtkTransferFunction(TransferFunctionImage table) {
        JsonArray colour = new JsonArray(), opacity = new JsonArray();
        for (int x = 0; x < table.width(); x++) {
            double t = (x + 0.5) / table.width();
            Rgba texel = table.texel(x, 0);
            colour.add(array(t, texel.r(), texel.g(), texel.b()));
            opacity.add(array(t, texel.a()));
        }
        JsonObject tf = new JsonObject();
        tf.add("color", colour);
        tf.add("opacity", opacity);
        return tf.toString();
    }

    private static JsonArray array(double... values) {
        JsonArray a = new JsonArray();
        for (double v : values) a.add(v);
        return a;
    }

    private static String str(Object value) {
        return String.valueOf(value);
    }

    private static JsonObject runPeer(
            Path python,
            Path script,
            Dataset dataset,
            ValueRange range,
            Path tf,
            String mapper,
            int frames,
            int warmUp,
            Path picture,
            Path log)
            throws IOException, InterruptedException {
        Volume v = dataset.volume();
        List<String> command = new ArrayList<>(List.of(
                python.toString(),
                script.toString(),
                "--raw",
                dataset.file().toString(),
                "--dims",
                str(v.nx()),
                str(v.ny()),
                str(v.nz()),
                "--dtype",
                v.type().label(),
                "--spacing",
                str(v.sx()),
                str(v.sy()),
                str(v.sz()),
                "--mode",
                "composite",
                "--mapper",
                mapper,
                "--size",
                str(SIZE),
                "--frames",
                str(frames),
                "--warmup",
                str(warmUp),
                "--contract-camera",
                str(Camera.DEFAULT_AZIMUTH),
                str(Camera.DEFAULT_DISTANCE),
                "--elevation",
                str(Camera.DEFAULT_ELEVATION),
                "--range",
                str(range.lo()),
                str(range.hi()),
                "--tf",
                tf.toString(),
                "--out",
                picture.toAbsolutePath().toString()));
        Path json = Path.of(log.toString().replaceAll("\\.log$", ".json"));
        ProcessBuilder builder =
                new ProcessBuilder(command).redirectError(log.toFile()).redirectOutput(json.toFile());
        builder.environment().remove("DISPLAY");
        builder.environment().put("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow");
        Process process = builder.start();
        if (!process.waitFor(PEER_TIMEOUT_MINUTES, TimeUnit.MINUTES)) {
            process.destroyForcibly();
            throw new IOException(
                    "bench_vtk.py (" + mapper + ") ran past " + PEER_TIMEOUT_MINUTES + " min; see " + log);
        }
        String last = Files.readAllLines(json).stream()
                .filter(l -> !l.isBlank())
                .reduce((a, b) -> b)
                .orElse("");
        if (process.exitValue() != 0 || !last.startsWith("{")) {
            throw new IOException("bench_vtk.py (" + mapper + ") exited with " + process.exitValue() + "; see " + log);
        }
        return JsonParser.parseString(last).getAsJsonObject();
    }
}
