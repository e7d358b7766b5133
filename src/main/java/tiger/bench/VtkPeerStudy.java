package tiger.bench;

import com.google.gson.JsonObject;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import javax.imageio.ImageIO;
import tiger.bench.EqualErrorStep.Setting;
import tiger.render.Classification;
import tiger.render.CompositingMode;
import tiger.render.ReferenceRenderer;
import tiger.render.RenderSettings;
import tiger.volume.ValueRange;

/**
 * The peer study at equal error (issue 13): Tiger DVR's composite frame against VTK's
 * {@code vtkGPUVolumeRayCastMapper} on the same Mesa and its {@code vtkFixedPointVolumeRayCastMapper} on the CPU
 * ({@link VtkPeer}), on the same voxels, TF, image size and camera orbit, with each renderer at a setting of equal
 * error rather than at equal step.
 * <p>
 * Error first, once per scene: each VTK mapper's discretization error is its image at the study's step
 * ({@value #STEP} voxel) against its own image at step 1/16 (docs/rendering.md section 6, measured on VTK as on
 * Tiger); Tiger DVR's error at each step of a ladder is against the float64 reference at step 1/16, and Tiger DVR
 * is timed at the cheapest setting, classification × step, within the fixed-point mapper's error
 * ({@link EqualErrorStep}). The images at step
 * 1/16 cost minutes on two cores, so they are made at a smaller size than the timed frames and kept in
 * {@value #CACHE} between runs ({@link ImageCache}), keyed by scene, size and TF.
 * <p>
 * Then time: both sides by the wall clock to {@code glFinish} (VTK: {@code Render} then
 * {@code WaitForCompletion}), in rounds of all three renderers, every other round in reverse order
 * ({@link RoundOrder}), since a shared machine drifts between the processes; each round gives its own ratios
 * ({@link PeerRound}). The TF goes to VTK as Tiger's baked table, one point per texel centre over the same value
 * range, with VTK's opacity unit distance at one voxel, as the contract's {@code α} is per reference step.
 */
final class VtkPeerStudy implements Study {
    private static final double STEP = 0.5, REFERENCE_STEP = 1.0 / 16;
    /**
     * Tiger DVR's steps to choose from, finest first: 0.25 for a peer more accurate than Tiger DVR at the study's
     * step, up to 4 for one much less accurate; 0.6 and 0.67 between 0.5 and 0.75, where pre-integration's error
     * crosses the fixed-point mapper's on the band TFs, so that a setting just over the bound at 0.75 need not fall
     * back to 0.5 (0.67 takes 1.12 times 0.75's pieces, 0.5 1.5 times).
     */
    private static final List<Double> LADDER = List.of(0.25, 0.5, 0.6, 0.67, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0);

    private static final String GPU = "gpu", FIXED = "fixed";
    /** The renderers of a round in their unreversed order: arm 0 is Tiger DVR, then the VTK mappers. */
    private static final List<String> ARMS = List.of("Tiger", GPU, FIXED);

    private static final String CACHE = "target/vtk-study-cache";

    /** A dataset with a TF: what one row of the study renders. */
    private record Scene(Dataset dataset, BenchTransferFunction tf) {
        String id() {
            return dataset.name() + "-" + tf.id();
        }

        /** The dataset and the TF's number, e.g. {@code engine TF 1}: the first two words of the TF's title. */
        String title() {
            String[] words = tf.title().split(" ", 3);
            return dataset.name() + " " + String.join(" ", List.of(words).subList(0, Math.min(2, words.length)));
        }

        ValueRange range() {
            return ValueRange.of(dataset.volume());
        }

        RenderSettings settings(int size, Setting setting) {
            return tf.applyTo(RenderSettings.builder(size, size))
                    .mode(CompositingMode.FRONT_TO_BACK)
                    .step(setting.step())
                    .classification(setting.classification())
                    .valueRange(range())
                    .build();
        }
    }

    /**
     * A scene's errors (in 1/255): each VTK mapper's at {@link #STEP}, Tiger DVR's per classification and ladder
     * step, and VTK's two images at step 1/16 against each other (how far apart the limits the mappers converge to
     * are).
     */
    private record Errors(Map<String, ImageError> vtk, Map<Setting, ImageError> tiger, ImageError vtkLimits) {
        Optional<EqualErrorStep.Choice> choice() {
            return EqualErrorStep.cheapestWithin(tiger, vtk.get(FIXED));
        }
    }

    /** The midpoint rule at {@code step}, the contract's default classification. */
    private static Setting midpoint(double step) {
        return new Setting(Classification.MIDPOINT, step);
    }

    /**
     * The sizes, frames and rounds of a profile: time at {@code timeSize}², errors at {@code errorSize}² (smaller:
     * a CPU reference at step 1/16 of 512² takes minutes on two cores, and the error depends little on the size).
     */
    private record Plan(int timeSize, int errorSize, int frames, int warmUp, int rounds) {}

    @Override
    public String name() {
        return "vtk";
    }

    @Override
    public String title() {
        return "Peer at equal error: VTK's GPU and fixed-point CPU volume mappers";
    }

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        VtkPeer peer = VtkPeer.of(Path.of(System.getProperty("tiger.shared", "../shared")));
        List<Scene> scenes = scenes(run);
        String missing = peer.missing()
                .orElse(scenes.isEmpty() ? "neither the engine nor the cthead dataset could be read" : null);
        if (missing != null) {
            run.log("vtk: skipped, " + missing);
            report.paragraph("Skipped: " + missing + ".");
            return;
        }
        boolean quick = run.profile().quick();
        Plan plan = quick ? new Plan(256, 64, 3, 1, 2) : new Plan(512, 256, 10, 2, 3);
        ImageCache cache = new ImageCache(Path.of(CACHE));
        Map<Scene, Errors> errors = new LinkedHashMap<>();
        List<PeerRound> rounds = new ArrayList<>();
        Table frames = new Table("scene", "round", "renderer", "step_voxels", "frame", "wall_ms");
        String peerMachine = "";
        for (Scene scene : scenes) {
            Path tf = report.file(scene.id() + "-tf.json");
            Files.writeString(tf, VtkPeer.transferFunction(scene.tf().table()));
            Path raw = Path.of(CACHE, scene.dataset().name() + ".raw");
            VtkPeer.writeRaw(scene.dataset().volume(), raw);
            Errors e = errors(run, report, peer, cache, scene, raw, tf, plan.errorSize());
            errors.put(scene, e);
            Timed timed = time(run, report, peer, scene, raw, tf, plan, e.choice(), frames);
            rounds.addAll(timed.rounds());
            peerMachine = timed.peerMachine();
        }
        report.paragraph(describe(scenes, plan, peerMachine));
        report.heading("Errors (1/255): each VTK mapper against itself, Tiger DVR against the reference");
        report.summary(errorTable(errors));
        report.paragraph("Tiger DVR's RMSE (max) against the reference at each step of the ladder:");
        report.table(ladderTable(errors));
        report.heading("Frame times per round");
        report.summary(PeerRound.table(rounds));
        List<String> shortfalls = PeerRound.shortfalls(rounds);
        report.check(
                "Tiger at equal or lower error is ≥ " + Formats.fixed(PeerRound.FIXED_GOAL, 0)
                        + "× faster than the fixed-point CPU mapper and ≥ " + Formats.fixed(PeerRound.GPU_GOAL, 0)
                        + "× faster than the GPU mapper in every round and scene",
                shortfalls.isEmpty(),
                shortfalls.isEmpty()
                        ? "in all " + rounds.size() + " rounds of " + scenes.size() + " scenes"
                        : "not in " + shortfalls.size() + " of " + rounds.size() + " rounds: "
                                + String.join("; ", shortfalls));
        report.csv("frames.csv", frames);
        report.csv("errors.csv", errorCsv(errors));
        for (Scene scene : scenes) {
            for (String renderer : List.of("tiger", "vtk-" + GPU, "vtk-" + FIXED)) {
                report.image(scene.id() + "-" + renderer + ".png", renderer + ", " + scene.title());
            }
        }
    }

    /** The scenes: the engine with TF 1, 2 and 3 and CThead with TF 1 and 3 (quick: TF 1 on each). */
    private static List<Scene> scenes(BenchRun run) {
        List<BenchTransferFunction> thesis = BenchTransferFunction.thesis();
        boolean quick = run.profile().quick();
        List<Scene> scenes = new ArrayList<>();
        run.datasets().real("engine").ifPresent(d -> {
            for (BenchTransferFunction tf : quick ? thesis.subList(0, 1) : thesis.subList(0, 3)) {
                scenes.add(new Scene(d, tf));
            }
        });
        run.datasets().real("cthead").ifPresent(d -> {
            for (BenchTransferFunction tf : quick ? List.of(thesis.get(0)) : List.of(thesis.get(0), thesis.get(2))) {
                scenes.add(new Scene(d, tf));
            }
        });
        return scenes;
    }

    /** A scene's rounds, and the VTK build and GL that bench_vtk reported. */
    private record Timed(List<PeerRound> rounds, String peerMachine) {}

    /**
     * {@code scene}'s rounds: Tiger DVR at its equal-error step (the finest of the ladder where none is) and VTK's
     * mappers at the study's step, every frame's time added to {@code frames}.
     */
    private static Timed time(
            BenchRun run,
            StudyReport report,
            VtkPeer peer,
            Scene scene,
            Path raw,
            Path tf,
            Plan plan,
            Optional<EqualErrorStep.Choice> choice,
            Table frames)
            throws Exception {
        Setting setting = choice.map(EqualErrorStep.Choice::setting).orElse(midpoint(LADDER.get(0)));
        double step = setting.step();
        List<PeerRound> rounds = new ArrayList<>();
        String peerMachine = "";
        for (int round = 0; round < plan.rounds(); round++) {
            double[] medians = new double[ARMS.size()];
            List<String> order = new ArrayList<>();
            for (int arm : RoundOrder.of(round, ARMS.size())) {
                order.add(ARMS.get(arm));
                String renderer = arm == 0 ? "tiger" : "vtk-" + ARMS.get(arm);
                run.log("vtk: " + scene.title() + ", round " + (round + 1) + ", " + renderer);
                Path picture = report.file(scene.id() + "-" + renderer + ".png");
                List<Double> ms;
                if (arm == 0) {
                    ms = tiger(run, scene, plan, setting, round == 0 ? picture : null);
                } else {
                    VtkPeer.Request request =
                            new VtkPeer.Request(ARMS.get(arm), plan.timeSize(), STEP, plan.frames(), plan.warmUp());
                    JsonObject result = peer.run(
                            request,
                            raw,
                            scene.dataset().volume(),
                            scene.range(),
                            tf,
                            picture,
                            report.file(scene.id() + "-" + renderer + ".log"));
                    ms = result.getAsJsonArray("frame_ms").asList().stream()
                            .map(j -> j.getAsDouble())
                            .toList();
                    peerMachine = "VTK " + result.get("vtk_version").getAsString() + " on "
                            + result.get("gl_renderer").getAsString() + ", "
                            + result.get("gl_version").getAsString();
                }
                for (int f = 0; f < ms.size(); f++) {
                    String name =
                            arm == 0 ? renderer + " " + setting.classification().cliName() : renderer;
                    frames.row(scene.id(), round + 1, name, arm == 0 ? step : STEP, f, ms.get(f));
                }
                medians[arm] = Spread.of(
                                ms.stream().mapToDouble(Double::doubleValue).toArray())
                        .median();
            }
            rounds.add(new PeerRound(
                    scene.title(),
                    round + 1,
                    String.join(", ", order),
                    step,
                    choice.isPresent(),
                    medians[0],
                    medians[1],
                    medians[2]));
        }
        return new Timed(rounds, peerMachine);
    }

    /** {@code scene}'s errors at {@code size}², the images at step 1/16 from the cache where they are there. */
    private static Errors errors(
            BenchRun run, StudyReport report, VtkPeer peer, ImageCache cache, Scene scene, Path raw, Path tf, int size)
            throws Exception {
        // the key names what the images depend on besides the scene's name: the TF's table and the voxels' shape
        String tag = scene.id() + "-" + size + "-"
                + Integer.toHexString((Files.readString(tf) + scene.dataset().volume()).hashCode());
        BufferedImage reference = cache.get(tag + "-reference", () -> {
            run.log("vtk: " + scene.title() + ", the CPU reference at step 1/16, " + size + "²");
            return new ReferenceRenderer(scene.dataset().volume())
                    .render(scene.settings(size, midpoint(REFERENCE_STEP)))
                    .toImage();
        });
        Map<String, ImageError> vtk = new LinkedHashMap<>();
        Map<String, BufferedImage> limits = new LinkedHashMap<>();
        for (String mapper : List.of(GPU, FIXED)) {
            BufferedImage fine = cache.get(tag + "-vtk-" + mapper, () -> {
                run.log("vtk: " + scene.title() + ", VTK " + mapper + " mapper at step 1/16, " + size + "²");
                return vtkImage(report, peer, scene, raw, tf, new VtkPeer.Request(mapper, size, REFERENCE_STEP, 1, 0));
            });
            BufferedImage coarse =
                    vtkImage(report, peer, scene, raw, tf, new VtkPeer.Request(mapper, size, STEP, 1, 0));
            vtk.put(mapper, ImageError.between(coarse, fine));
            limits.put(mapper, fine);
        }
        Map<Setting, ImageError> tiger = run.onGl(gl -> {
            GpuScene gpu = GpuScene.upload(gl, scene.dataset().volume(), false);
            try {
                Map<Setting, ImageError> ladder = new LinkedHashMap<>();
                for (Classification c : Classification.values()) {
                    for (double step : LADDER) {
                        Setting setting = new Setting(c, step);
                        gpu.renderer().render(gl, scene.settings(size, setting));
                        ladder.put(setting, ImageError.between(gpu.renderer().image(gl), reference));
                    }
                }
                return ladder;
            } finally {
                gpu.dispose(gl);
            }
        });
        return new Errors(vtk, tiger, ImageError.between(limits.get(FIXED), limits.get(GPU)));
    }

    /** One picture of {@code request} at the contract's camera, kept in the report folder. */
    private static BufferedImage vtkImage(
            StudyReport report, VtkPeer peer, Scene scene, Path raw, Path tf, VtkPeer.Request request)
            throws Exception {
        String name = scene.id() + "-error-vtk-" + request.mapper() + "-step-"
                + (request.step() == REFERENCE_STEP ? "1_16" : String.valueOf(request.step()));
        Path picture = report.file(name + ".png");
        peer.run(request, raw, scene.dataset().volume(), scene.range(), tf, picture, report.file(name + ".log"));
        BufferedImage image = ImageIO.read(picture.toFile());
        if (image == null) throw new IOException("bench_vtk.py wrote no readable PNG at " + picture);
        return image;
    }

    /** Tiger DVR's frame times over the orbit at {@code setting}, writing the first position's picture if asked. */
    private static List<Double> tiger(BenchRun run, Scene scene, Plan plan, Setting setting, Path picture)
            throws Exception {
        Orbit orbit = Orbit.ring(plan.frames());
        RenderSettings settings = scene.settings(plan.timeSize(), setting);
        return run.onGl(gl -> {
            GpuScene gpu = GpuScene.upload(gl, scene.dataset().volume(), false);
            try {
                Measurement m = new FrameSampler(run.clock(), plan.warmUp(), 1)
                        .measure(gl, orbit, new Arm("tiger", gpu.renderer(), settings));
                if (picture != null) {
                    gpu.renderer()
                            .render(
                                    gl,
                                    settings.toBuilder().camera(orbit.camera(0)).build());
                    ImageIO.write(gpu.renderer().image(gl), "png", picture.toFile());
                }
                return m.frames().stream().map(f -> f.time().wallMs()).toList();
            } finally {
                gpu.dispose(gl);
            }
        });
    }

    private static String describe(List<Scene> scenes, Plan plan, String peerMachine) {
        return "Composite, the contract's camera (elevation 20°, distance 3 × the largest extent, 30° field of view). "
                + "Errors at " + plan.errorSize() + "×" + plan.errorSize() + " at azimuth 30°: each VTK mapper's "
                + "image at step " + STEP + " voxel against its own at step 1/16, Tiger DVR's with each "
                + "classification (midpoint, pre-integrated) at each step of " + LADDER + " against the float64 "
                + "CPU reference at step 1/16; Tiger DVR is timed at the cheapest setting whose RMSE and max are "
                + "both within the fixed-point mapper's: the coarsest step, the midpoint rule at a tie (the "
                + "finest midpoint step where none is); the images at step 1/16 come from " + CACHE
                + " where an earlier run left them. Times at "
                + plan.timeSize() + "×" + plan.timeSize() + " over " + plan.frames() + " azimuths 360/"
                + plan.frames() + "° apart after " + plan.warmUp() + " warm-up frame(s), in " + plan.rounds()
                + " round(s) per scene, every other round in reverse order; wall clock to glFinish, median of the "
                + "round's frames. " + peerMachine + ". Scenes: "
                + String.join(", ", scenes.stream().map(Scene::title).toList())
                + " (TFs over each volume's own range). A ratio above 1: Tiger DVR is faster.";
    }

    /** Per scene: the peers' errors, Tiger DVR's at the study's step, the step chosen and its error. */
    private static Table errorTable(Map<Scene, Errors> errors) {
        Table table = new Table(
                "scene",
                "VTK fixed RMSE (max)",
                "VTK GPU RMSE (max)",
                "Tiger at step " + STEP,
                "Tiger setting chosen",
                "Tiger there",
                "VTK fixed vs GPU at 1/16");
        errors.forEach((scene, e) -> table.row(
                scene.title(),
                describe(e.vtk.get(FIXED)),
                describe(e.vtk.get(GPU)),
                describe(e.tiger.get(midpoint(STEP))),
                e.choice().map(c -> c.setting().label()).orElse("none within"),
                e.choice().map(c -> describe(c.error())).orElse(""),
                describe(e.vtkLimits)));
        return table;
    }

    /** Tiger DVR's error with each classification at every step of the ladder. */
    private static Table ladderTable(Map<Scene, Errors> errors) {
        List<String> header = new ArrayList<>(List.of("scene", "classification"));
        LADDER.forEach(s -> header.add("step " + s));
        Table table = new Table(header.toArray(String[]::new));
        errors.forEach((scene, e) -> {
            for (Classification c : Classification.values()) {
                List<Object> row = new ArrayList<>(List.of(scene.title(), c.cliName()));
                LADDER.forEach(s -> row.add(describe(e.tiger.get(new Setting(c, s)))));
                table.row(row.toArray());
            }
        });
        return table;
    }

    private static Table errorCsv(Map<Scene, Errors> errors) {
        Table csv = new Table("scene", "renderer", "classification", "step_voxels", "rmse_255", "max_255");
        errors.forEach((scene, e) -> {
            e.vtk.forEach((mapper, error) -> csv.row(scene.id(), "vtk-" + mapper, "", STEP, error.rmse(), error.max()));
            e.tiger.forEach((s, error) ->
                    csv.row(scene.id(), "tiger", s.classification().cliName(), s.step(), error.rmse(), error.max()));
        });
        return csv;
    }

    private static String describe(ImageError e) {
        return Formats.fixed(e.rmse(), 2) + " (" + e.max() + ")";
    }
}
