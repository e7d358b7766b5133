package tiger.cli;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import java.nio.file.Path;
import java.util.List;
import tiger.bench.SyntheticPyramid;

/**
 * {@code ./tiger generate-large}: writes the streaming benchmark's synthetic uint16 OME-Zarr pyramid (by default
 * 4096×4096×2048, 64 GiB of voxels) and prints one JSON line of what it wrote and how fast.
 */
final class GenerateLargeCommand implements Command {
    @Override
    public String name() {
        return "generate-large";
    }

    @Override
    public String usage() {
        return "generate-large --out DIR.ome.zarr [--size NX NY NZ] [--threads N]   write the synthetic uint16 OME-Zarr"
                + " pyramid of the streaming benchmark (default 4096 4096 2048: 64 GiB of voxels)";
    }

    @Override
    public int run(Args args) throws Exception {
        Path out = Path.of(args.required("out"));
        int[] size = SyntheticPyramid.FULL_SIZE.clone();
        List<String> given = args.values("size", 3, 3);
        if (given != null) {
            for (int a = 0; a < 3; a++) {
                size[a] = Args.parseInt("size", given.get(a));
                if (size[a] < 1) throw new UsageException("--size takes three sizes of at least 1, got " + given);
            }
        }
        int threads = args.integer("threads", Runtime.getRuntime().availableProcessors());
        if (threads < 1) throw new UsageException("--threads takes at least 1, got " + threads);
        args.rejectUnused();
        SyntheticPyramid.Report r = SyntheticPyramid.write(out, size, threads);
        JsonObject o = new JsonObject();
        o.addProperty("out", out.toString());
        o.add("levels", ConvertCommand.dims(r.levels()));
        o.addProperty("chunksWritten", r.chunksWritten());
        o.addProperty("chunksOmitted", r.chunksOmitted());
        o.addProperty("storedBytes", r.storedBytes());
        o.addProperty("voxels", r.voxels());
        JsonArray levelSeconds = new JsonArray();
        for (double t : r.levelSeconds()) levelSeconds.add(Math.round(t * 1000) / 1000.0);
        o.add("levelSeconds", levelSeconds);
        o.addProperty("seconds", Math.round(r.seconds() * 1000) / 1000.0);
        o.addProperty("voxelsPerSecond", Math.round(r.voxels() / r.seconds()));
        System.out.println(o);
        return 0;
    }
}
