package tiger.cli;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import tiger.math.Camera;
import tiger.math.Rgb;
import tiger.math.Rgba;
import tiger.math.Vec3;
import tiger.render.BrickedVolume;
import tiger.render.Classification;
import tiger.render.ClipPlane;
import tiger.render.Clipping;
import tiger.render.CompositingMode;
import tiger.render.GradientSource;
import tiger.render.HeadlessRenderer;
import tiger.render.IsoSurface;
import tiger.render.OutOfCoreStore;
import tiger.render.ReferenceRenderer;
import tiger.render.ReferenceResult;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.GradientVolume;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/** {@code ./tiger render}: one image on the GPU (or with the CPU reference), headless, and a JSON line about it. */
final class RenderCommand implements Command {
    /** The composite's TF when none is given: the thesis's band in the middle of the range. */
    static final TransferFunction DEFAULT_TF = TransferFunctionPresets.middleBand();

    private static final String TIMING = "glFinish + System.nanoTime, after one warm-up frame";

    @Override
    public String name() {
        return "render";
    }

    @Override
    public String usage() {
        return "render --volume PATH [raw/slice options] --mode ftb|btf|mip|aip|minip|iso [--tf FILE.png | --tf2d FILE.png]\n"
                + "           [--iso VALUE R G B A]...\n"
                + "           [--gradient shader|precomputed] --size W H [--azimuth A --elevation B --distance D]\n"
                + "           [--fov DEG | --ortho HEIGHT] [--step S] [--ert T] [--jitter] [--shade] [--range LO HI]\n"
                + "           [--classification midpoint|preintegrated]\n"
                + "           [--background R G B] [--crop X0 X1 Y0 Y1 Z0 Z1] [--clip NX NY NZ E]... [--reference] [--frames N]\n"
                + "           [--gpu-budget MIB] [--stream [--host-budget MIB]]\n"
                + "           --out FILE.png\n"
                + "  --crop keeps the box X0..X1, Y0..Y1, Z0..Z1 of the volume (texture coordinates in [0, 1]); each --clip\n"
                + "  keeps the half-space NX*x + NY*y + NZ*z <= E of the world (the box centred at 0, largest side 1), up to 6;\n"
                + "  a volume whose file places it in the patient is shown there: x towards the patient's left, y superior,\n"
                + "  z anterior, so azimuth 0 is the front view (the crop box still counts the file's voxels);\n"
                + "  --mode iso shows up to 4 isosurfaces, each --iso at a normalized VALUE in [0, 1] with colour and opacity;\n"
                + "  a volume larger than GL_MAX_3D_TEXTURE_SIZE on an axis or than --gpu-budget (default 1024 MiB) renders\n"
                + "  as bricks, of the finest level that fits\n"
                + "  --stream renders an OME-Zarr folder or URL out of core: bricks read through a host cache of --host-budget\n"
                + "  (default 1024 MiB), frames until every brick the view needs is in, a 1D TF and shader gradients only\n"
                + "  --classification preintegrated (ftb, btf with a 1D TF, no --shade or --jitter) integrates each step's\n"
                + "  colour and opacity between its two ends, more accurate than the midpoint rule at the same --step";
    }

    @Override
    public int run(Args args) throws Exception {
        VolumeArgs source = VolumeArgs.parse(args);
        RenderSettings settings = settings(args);
        boolean reference = args.flag("reference");
        int frames = args.integer("frames", 1);
        if (frames < 1) throw new UsageException("--frames must be at least 1");
        long gpuBudget = args.mebibytes("gpu-budget", BrickedVolume.DEFAULT_GPU_BUDGET_BYTES);
        boolean stream = args.flag("stream");
        long hostBudget = args.mebibytes("host-budget", OutOfCoreStore.DEFAULT_HOST_BUDGET_BYTES);
        if (args.has("host-budget") && !stream) throw new UsageException("--host-budget goes with --stream");
        File out = new File(args.required("out"));
        args.rejectUnused();
        JsonObject json = new JsonObject();
        BufferedImage image;
        long samples;
        double[] ms;
        if (stream) {
            StreamedRender.check(settings, reference);
            StreamedRender.Result r = StreamedRender.render(source, settings, frames, hostBudget, gpuBudget, json);
            ms = r.ms();
            image = r.image();
            samples = r.samples();
            json.addProperty("timing", TIMING);
        } else if (reference) {
            Volume volume = source.read();
            ms = new double[frames];
            ReferenceRenderer cpu = new ReferenceRenderer(volume);
            ReferenceResult r = null;
            for (int f = 0; f < frames; f++) {
                long t0 = System.nanoTime();
                r = cpu.render(settings);
                ms[f] = (System.nanoTime() - t0) / 1e6;
            }
            image = r.toImage();
            samples = r.samples();
            json.addProperty("renderer", "CPU reference (float64)");
        } else {
            Volume volume = source.read();
            try (HeadlessRenderer gpu = HeadlessRenderer.open(volume, false, gpuBudget)) {
                if (settings.needsGradient() && settings.gradientSource() == GradientSource.PRECOMPUTED) {
                    gpu.setGradients(GradientVolume.compute(volume, settings.rangeFor(volume)));
                }
                ms = gpu.time(settings, frames);
                image = gpu.image(settings);
                samples = gpu.statistics(settings).samples();
                json.addProperty("renderer", gpu.info().renderer());
                json.addProperty("gl", gpu.info().version());
                json.addProperty("route", gpu.info().route().name());
                gpu.brickLevel().ifPresent(level -> json.addProperty("brick_level", level));
            }
            json.addProperty("timing", TIMING);
        }
        SliceCommand.write(image, out);
        double[] sorted = ms.clone();
        Arrays.sort(sorted);
        json.addProperty(
                "frame_ms", frames % 2 == 1 ? sorted[frames / 2] : (sorted[frames / 2 - 1] + sorted[frames / 2]) / 2);
        json.addProperty("frames", frames);
        json.addProperty("samples", samples);
        json.add("settings", describe(settings));
        json.addProperty("out", out.getPath());
        System.out.println(json);
        return 0;
    }

    /** The render settings the options give, with the contract's defaults for the rest. */
    static RenderSettings settings(Args args) throws java.io.IOException {
        List<String> size = args.values("size", 2, 2);
        if (size == null) throw new UsageException("--size W H is required");
        RenderSettings.Builder b =
                RenderSettings.builder(Args.parseInt("size", size.get(0)), Args.parseInt("size", size.get(1)));
        String tf = args.string("tf", null), tf2d = args.string("tf2d", null);
        if (tf != null && tf2d != null) throw new UsageException("give --tf or --tf2d, not both");
        if (tf != null) b.transferFunction1D(TransferFunctionImage.read(Path.of(tf)));
        if (tf2d != null) b.transferFunction2D(TransferFunctionImage.read(Path.of(tf2d)));
        CompositingMode mode = CompositingMode.parse(args.required("mode"));
        if (tf == null && tf2d == null && !mode.isProjection() && mode != CompositingMode.ISO) {
            b.transferFunction1D(DEFAULT_TF.bake(TransferFunction.DEFAULT_RESOLUTION));
        }
        b.isoSurfaces(isoSurfaces(args));
        b.mode(mode);
        b.gradientSource(GradientSource.parse(args.string("gradient", "shader")));
        Camera camera = Camera.defaults()
                .withOrbit(
                        args.number("azimuth", Camera.DEFAULT_AZIMUTH),
                        args.number("elevation", Camera.DEFAULT_ELEVATION),
                        args.number("distance", Camera.DEFAULT_DISTANCE));
        if (args.has("fov") && args.has("ortho")) throw new UsageException("give --fov or --ortho, not both");
        if (args.has("fov")) camera = camera.withPerspective(args.number("fov", Camera.DEFAULT_FIELD_OF_VIEW));
        if (args.has("ortho")) camera = camera.withOrthographic(args.number("ortho", Camera.DEFAULT_VIEW_HEIGHT));
        b.camera(camera);
        b.step(args.number("step", RenderSettings.DEFAULT_STEP));
        b.ertThreshold(args.number("ert", RenderSettings.DEFAULT_ERT_THRESHOLD));
        b.jitter(args.flag("jitter"));
        b.classification(Classification.parse(args.string("classification", "midpoint")));
        if (args.flag("shade")) b.shading(Shading.DEFAULT);
        List<String> range = args.values("range", 2, 2);
        if (range != null)
            b.valueRange(
                    new ValueRange(Args.parseDouble("range", range.get(0)), Args.parseDouble("range", range.get(1))));
        b.clipping(clipping(args));
        List<String> bg = args.values("background", 3, 3);
        if (bg != null) {
            b.background(new Rgb(
                    Args.parseDouble("background", bg.get(0)),
                    Args.parseDouble("background", bg.get(1)),
                    Args.parseDouble("background", bg.get(2))));
        }
        return b.build();
    }

    /** The isosurfaces of {@code --iso VALUE R G B A}, repeatable. */
    private static List<IsoSurface> isoSurfaces(Args args) {
        List<IsoSurface> surfaces = new ArrayList<>();
        for (List<String> iso : args.repeated("iso", 5)) {
            double[] v =
                    iso.stream().mapToDouble(x -> Args.parseDouble("iso", x)).toArray();
            try {
                surfaces.add(new IsoSurface(v[0], new Rgba(v[1], v[2], v[3], v[4])));
            } catch (IllegalArgumentException e) {
                throw new UsageException("--iso: " + e.getMessage());
            }
        }
        return surfaces;
    }

    /** The crop box ({@code --crop}) and clip planes ({@code --clip}, repeatable) the options give. */
    private static Clipping clipping(Args args) {
        Clipping clipping = Clipping.NONE;
        List<String> crop = args.values("crop", 6, 6);
        if (crop != null) {
            double[] c =
                    crop.stream().mapToDouble(v -> Args.parseDouble("crop", v)).toArray();
            try {
                clipping = clipping.withCrop(new Vec3(c[0], c[2], c[4]), new Vec3(c[1], c[3], c[5]));
            } catch (IllegalArgumentException e) {
                throw new UsageException("--crop: " + e.getMessage());
            }
        }
        List<ClipPlane> planes = new ArrayList<>();
        try {
            for (List<String> p : args.repeated("clip", 4)) {
                double[] v =
                        p.stream().mapToDouble(x -> Args.parseDouble("clip", x)).toArray();
                planes.add(new ClipPlane(new Vec3(v[0], v[1], v[2]), v[3]));
            }
            return clipping.withPlanes(planes);
        } catch (IllegalArgumentException e) {
            throw new UsageException("--clip: " + e.getMessage());
        }
    }

    static JsonObject describe(RenderSettings s) {
        JsonObject o = new JsonObject();
        o.addProperty("mode", s.mode().cliName());
        o.addProperty("width", s.width());
        o.addProperty("height", s.height());
        o.addProperty("step", s.step());
        o.addProperty("ert", s.ertThreshold());
        o.addProperty("jitter", s.jitter());
        o.addProperty("classification", s.classification().cliName());
        o.addProperty("shading", s.isShaded());
        o.addProperty("tf", s.transferFunction2D() != null ? "2D" : s.transferFunction1D() != null ? "1D" : "none");
        o.addProperty("gradient", s.gradientSource().cliName());
        if (s.mode() == CompositingMode.ISO) {
            JsonArray surfaces = new JsonArray();
            for (IsoSurface i : s.isoSurfaces()) {
                surfaces.add(numbers(
                        i.value(),
                        i.colour().r(),
                        i.colour().g(),
                        i.colour().b(),
                        i.colour().a()));
            }
            o.add("iso", surfaces);
        }
        Clipping clip = s.clipping();
        if (!clip.cropsNothing()) {
            Vec3 lo = clip.cropMin(), hi = clip.cropMax();
            o.add("crop", numbers(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z()));
        }
        if (!clip.planes().isEmpty()) {
            JsonArray planes = new JsonArray();
            for (ClipPlane p : clip.planes())
                planes.add(numbers(p.normal().x(), p.normal().y(), p.normal().z(), p.offset()));
            o.add("clip", planes);
        }
        Camera c = s.camera();
        o.addProperty("azimuth", c.azimuth());
        o.addProperty("elevation", c.elevation());
        o.addProperty("distance", c.distance());
        if (c.orthographic()) o.addProperty("ortho", c.viewHeight());
        else o.addProperty("fov", c.fieldOfView());
        return o;
    }

    static JsonArray numbers(double... values) {
        JsonArray a = new JsonArray();
        for (double v : values) a.add(v);
        return a;
    }
}
