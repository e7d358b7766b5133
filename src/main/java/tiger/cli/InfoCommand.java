package tiger.cli;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import tiger.volume.Volume;

/** {@code ./tiger info}: one JSON line describing a volume. */
final class InfoCommand implements Command {
    @Override
    public String name() { return "info"; }

    @Override
    public String usage() { return "info --volume PATH [raw/slice options]   print dims, spacing, type, min, max, mean,"
                + " the file's display window and what the reader warned of, as JSON"; }

    @Override
    public int run(Args args) throws Exception {
        VolumeArgs source = VolumeArgs.parse(args);
        args.rejectUnused();
        Volume v = source.read();
        JsonObject o = new JsonObject();
        o.addProperty("file", source.path().toString());
        o.add("dims", array(v.nx(), v.ny(), v.nz()));
        o.add("spacing", array(v.sx(), v.sy(), v.sz()));
        o.addProperty("type", v.type().label());
        o.addProperty("min", v.min());
        o.addProperty("max", v.max());
        o.addProperty("mean", mean(v));
        v.window().ifPresent(w -> o.add("window", array(w.lo(), w.hi())));
        JsonArray warnings = new JsonArray();
        v.warnings().forEach(warnings::add);
        o.add("warnings", warnings);
        System.out.println(o);
        return 0;
    }

    /** The mean physical value, summed in long for integer data so that it is exact. */
    static double mean(Volume v) {
        long n = v.voxelCount();
        double sum = 0;
        for (long i = 0; i < n; i++) sum += v.stored(i);
        return v.slope() * (sum / n) + v.intercept();
    }

    private static JsonArray array(Number... values) {
        JsonArray a = new JsonArray();
        for (Number x : values) a.add(x);
        return a;
    }
}
