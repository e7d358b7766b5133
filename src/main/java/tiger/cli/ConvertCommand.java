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
        JsonArray dims = new JsonArray();
        for (Volume v : levels) {
            JsonArray d = new JsonArray();
            d.add(v.nx());
            d.add(v.ny());
            d.add(v.nz());
            dims.add(d);
        }
        o.add("levels", dims);
        System.out.println(o);
        return 0;
    }
}
