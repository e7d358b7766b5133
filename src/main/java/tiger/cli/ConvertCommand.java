package tiger.cli;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import java.nio.file.Path;
import java.util.List;
import tiger.volume.Volume;
import tiger.volume.zarr.OmeZarrWriter;

/** {@code ./tiger convert}: any volume Tiger reads, written as an OME-Zarr pyramid; prints one JSON line of its levels. */
final class ConvertCommand implements Command {
    @Override
    public String name() {
        return "convert";
    }

    @Override
    public String usage() {
        return "convert --volume IN [volume options] --out DIR.ome.zarr   write an OME-Zarr v2 pyramid (64³ zlib chunks,"
                + " 2x2x2 means down to 64 voxels a side)";
    }

    @Override
    public int run(Args args) throws Exception {
        VolumeArgs source = VolumeArgs.parse(args);
        Path out = Path.of(args.required("out"));
        args.rejectUnused();
        List<Volume> levels = OmeZarrWriter.write(source.read(), out);
        JsonObject o = new JsonObject();
        o.addProperty("out", out.toString());
        o.add("levels", dims(levels.stream().map(OmeZarrWriter.Level::of).toList()));
        System.out.println(o);
        return 0;
    }

    /** The sizes of a pyramid's levels as JSON, {@code [[nx, ny, nz], ...]}, finest first. */
    static JsonArray dims(List<OmeZarrWriter.Level> levels) {
        JsonArray dims = new JsonArray();
        for (OmeZarrWriter.Level l : levels) {
            JsonArray d = new JsonArray();
            d.add(l.nx());
            d.add(l.ny());
            d.add(l.nz());
            dims.add(d);
        }
        return dims;
    }
}
