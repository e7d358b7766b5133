package tiger.cli;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import tiger.volume.PatientOrientation;
import tiger.volume.Volume;
import tiger.volume.io.DicomSeriesSummary;
import tiger.volume.io.Volumes;

/** {@code ./tiger info}: one JSON line describing a volume. */
final class InfoCommand implements Command {
    @Override
    public String name() {
        return "info";
    }

    @Override
    public String usage() {
        return "info --volume PATH [raw/slice options]   print dims, spacing, type, min, max, mean,"
                + " the file's display window, a DICOM folder's series, its index-to-RAS+ affine and orientation code (RAS, LPI, oblique)"
                + " and what the reader warned of, as JSON";
    }

    @Override
    public int run(Args args) throws Exception {
        VolumeArgs source = VolumeArgs.parse(args);
        args.rejectUnused();
        Volume v = source.read();
        JsonObject o = new JsonObject();
        o.addProperty("file", source.name());
        o.add("dims", array(v.nx(), v.ny(), v.nz()));
        o.add("spacing", array(v.sx(), v.sy(), v.sz()));
        o.addProperty("type", v.type().label());
        o.addProperty("min", v.min());
        o.addProperty("max", v.max());
        o.addProperty("mean", mean(v));
        v.window().ifPresent(w -> o.add("window", array(w.lo(), w.hi())));
        v.affine().ifPresent(m -> {
            JsonArray rows = new JsonArray();
            // + 0.0 prints the -0.0 of a negated zero (DICOM's LPS turned to RAS) as 0.0
            for (int r = 0; r < 4; r++)
                rows.add(array(m.get(r, 0) + 0.0, m.get(r, 1) + 0.0, m.get(r, 2) + 0.0, m.get(r, 3) + 0.0));
            o.add("affine", rows);
            o.addProperty("orientation", PatientOrientation.code(m));
        });
        Path path = source.path().orElse(null);
        if (path != null && Files.isDirectory(path)) {
            List<DicomSeriesSummary> series = Volumes.dicomSeries(path);
            if (series.size() > 1) o.add("series", series(series));
        }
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

    /** Each series of a DICOM folder: UID, files, frames, and its refusal when it cannot be read. */
    private static JsonArray series(List<DicomSeriesSummary> summaries) {
        JsonArray list = new JsonArray();
        for (DicomSeriesSummary s : summaries) {
            JsonObject o = new JsonObject();
            o.addProperty("uid", s.uid());
            o.addProperty("files", s.files());
            o.addProperty("frames", s.frames());
            if (s.refusal() != null) o.addProperty("refused", s.refusal());
            list.add(o);
        }
        return list;
    }

    private static JsonArray array(Number... values) {
        JsonArray a = new JsonArray();
        for (Number x : values) a.add(x);
        return a;
    }
}
