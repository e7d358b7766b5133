package tiger.bench;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import tiger.math.Camera;
import tiger.math.Rgba;
import tiger.tf.TransferFunctionImage;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * VTK's volume mappers as the peer study runs them: {@code peers/bench_vtk.py} of the shared folder, one process
 * per configuration, run by a Python that has VTK from PyPI, offscreen on EGL. The volume goes to it as a raw file
 * of exactly the voxels Tiger DVR renders, written once per dataset.
 *
 * @param python the Python with VTK and numpy
 * @param script {@code bench_vtk.py}
 */
record VtkPeer(Path python, Path script) {
    static final String DEFAULT_PYTHON = "/tmp/vtkvenv/bin/python";
    private static final long TIMEOUT_MINUTES = 10;

    /** One run of a mapper: image size, step in voxels of the finest axis, timed frames after warm-up ones. */
    record Request(String mapper, int size, double step, int frames, int warmUp) {}

    /**
     * The peer of the shared folder {@code shared}, with the Python of {@code -Dtiger.vtk.python}, else
     * {@code $TIGER_VTK_PYTHON}, else {@value #DEFAULT_PYTHON}.
     */
    static VtkPeer of(Path shared) {
        Path python = Path.of(Optional.ofNullable(System.getProperty("tiger.vtk.python"))
                .or(() -> Optional.ofNullable(System.getenv("TIGER_VTK_PYTHON")))
                .orElse(DEFAULT_PYTHON));
        return new VtkPeer(python, shared.resolve("peers/bench_vtk.py"));
    }

    /** Why this peer cannot run, or empty when it can. */
    Optional<String> missing() {
        if (!Files.isExecutable(python)) {
            return Optional.of("no Python at " + python + " (run bench/peer_vtk.sh, or set "
                    + "-Dtiger.vtk.python / TIGER_VTK_PYTHON to a Python with VTK)");
        }
        if (!Files.isRegularFile(script))
            return Optional.of("no " + script.toAbsolutePath().normalize());
        return Optional.empty();
    }

    /** Writes {@code volume}'s stored voxels, little-endian, x fastest, to {@code raw} unless it is there already. */
    static void writeRaw(Volume volume, Path raw) throws IOException {
        if (Files.isRegularFile(raw) && Files.size(raw) == volume.byteCount()) return;
        Files.createDirectories(raw.getParent());
        try (FileChannel out = FileChannel.open(
                raw, StandardOpenOption.CREATE, StandardOpenOption.WRITE, StandardOpenOption.TRUNCATE_EXISTING)) {
            ByteBuffer data = volume.data();
            while (data.hasRemaining()) out.write(data);
        }
    }

    /**
     * Runs {@code request} on the raw file {@code raw} of {@code volume} with the TF file {@code tf} over the
     * value range {@code range}, at the contract's camera (orbiting from its default azimuth); writes the picture at
     * that azimuth to {@code picture}, VTK's messages to {@code log}, and returns bench_vtk's JSON line.
     */
    JsonObject run(Request request, Path raw, Volume volume, ValueRange range, Path tf, Path picture, Path log)
            throws IOException, InterruptedException {
        // bench_vtk maps the TF over stored values; the range is over values after the volume's rescale
        double lo = (range.lo() - volume.intercept()) / volume.slope(),
                hi = (range.hi() - volume.intercept()) / volume.slope();
        double finest = Math.min(volume.sx(), Math.min(volume.sy(), volume.sz()));
        List<String> command = new ArrayList<>(List.of(
                python.toString(),
                script.toString(),
                "--raw",
                raw.toString(),
                "--dims",
                str(volume.nx()),
                str(volume.ny()),
                str(volume.nz()),
                "--dtype",
                volume.type().label(),
                "--spacing",
                str(volume.sx()),
                str(volume.sy()),
                str(volume.sz()),
                "--mode",
                "composite",
                "--mapper",
                request.mapper(),
                "--size",
                str(request.size()),
                "--sample-distance",
                str(request.step() * finest),
                "--frames",
                str(request.frames()),
                "--warmup",
                str(request.warmUp()),
                "--contract-camera",
                str(Camera.DEFAULT_AZIMUTH),
                str(Camera.DEFAULT_DISTANCE),
                "--elevation",
                str(Camera.DEFAULT_ELEVATION),
                "--range",
                str(Math.min(lo, hi)),
                str(Math.max(lo, hi)),
                "--tf",
                tf.toString(),
                "--out",
                picture.toAbsolutePath().toString()));
        Path json = Path.of(log.toString().replaceAll("\\.log$", "") + ".json");
        ProcessBuilder builder =
                new ProcessBuilder(command).redirectError(log.toFile()).redirectOutput(json.toFile());
        builder.environment().remove("DISPLAY");
        builder.environment().put("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow");
        Process process = builder.start();
        String what = "bench_vtk.py (" + request.mapper() + " mapper, step " + request.step() + ")";
        if (!process.waitFor(TIMEOUT_MINUTES, TimeUnit.MINUTES)) {
            process.destroyForcibly();
            throw new IOException(what + " ran past " + TIMEOUT_MINUTES + " min; see " + log);
        }
        String last = Files.readAllLines(json).stream()
                .filter(l -> !l.isBlank())
                .reduce((a, b) -> b)
                .orElse("");
        if (process.exitValue() != 0 || !last.startsWith("{")) {
            throw new IOException(what + " exited with " + process.exitValue() + "; see " + log);
        }
        return JsonParser.parseString(last).getAsJsonObject();
    }

    /** bench_vtk's TF file: one colour and one opacity point per texel centre of the baked 1D table. */
    static String transferFunction(TransferFunctionImage table) {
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
}
