package tiger.volume.zarr;

import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * An OME-Zarr image: the first {@code multiscales} entry of a store's root {@code .zattrs}, its levels from finest
 * (0) to coarsest, each a {@link ZarrArray} with its voxel size ({@code scale}) and the position of its first voxel's
 * centre ({@code translation}). A store with a root {@code .zarray} and no multiscales is one level of spacing 1.
 * Everything is validated when opened, before any voxel is read: the level paths as store keys, the axes (the last
 * three must be the spatial z, y, x), every scale and translation finite, scales positive.
 */
public final class OmeZarr {
    /** The most levels a pyramid may have: a halving pyramid of 2^31 voxels a side has 32. */
    public static final int MAX_LEVELS = 32;
    /** The key of the attribute where Tiger keeps the rescale to physical values (OME-Zarr has none). */
    static final String RESCALE = "tiger-rescale";
    /** The field of OME-Zarr's rendering settings whose {@code min} and {@code max} are the data's stored range. */
    static final String WINDOW = "omero.channels[0].window";

    /**
     * One resolution level.
     * @param path the level's key prefix in the store
     * @param array the level's array
     * @param scale the voxel size along x, y, z
     * @param translation where the centre of voxel (0, 0, 0) lies, along x, y, z
     */
    public record Level(String path, ZarrArray array, double[] scale, double[] translation) {}

    private final ZarrStore store;
    private final List<Level> levels;
    private final double slope, intercept;
    private final Optional<ValueRange> valueRange;

    private OmeZarr(
            ZarrStore store, List<Level> levels, double slope, double intercept, Optional<ValueRange> valueRange) {
        this.store = store;
        this.levels = List.copyOf(levels);
        this.slope = slope;
        this.intercept = intercept;
        this.valueRange = valueRange;
    }

    /**
     * Opens the image of {@code store}.
     * @param store the store
     * @return the image
     * @throws VolumeException naming the store, key and field when metadata is missing or refused
     */
    public static OmeZarr open(ZarrStore store) throws VolumeException {
        Optional<byte[]> attrs = store.read(".zattrs", MetadataJson.MAX_BYTES);
        JsonObject root = attrs.isPresent() ? MetadataJson.parse(store, ".zattrs", attrs.get()) : new JsonObject();
        MetadataJson j = MetadataJson.of(store, ".zattrs");
        double slope = 1, intercept = 0;
        if (root.has(RESCALE)) {
            JsonObject r = j.object(root.get(RESCALE), RESCALE);
            slope = j.real(j.required(r, RESCALE + ".slope", "slope"), RESCALE + ".slope", false);
            intercept = j.real(j.required(r, RESCALE + ".intercept", "intercept"), RESCALE + ".intercept", false);
            if (slope == 0) throw j.bad(RESCALE + ".slope", "must not be 0");
        }
        Optional<ValueRange> range = window(j, root, slope, intercept);
        if (!root.has("multiscales")) {
            ZarrArray only = ZarrArray.open(store, "");
            return new OmeZarr(
                    store,
                    List.of(new Level("", only, new double[] {1, 1, 1}, new double[3])),
                    slope,
                    intercept,
                    range);
        }
        JsonArray all = j.array(root.get("multiscales"), "multiscales");
        if (all.isEmpty()) throw j.bad("multiscales", "is empty");
        JsonObject ms = j.object(all.get(0), "multiscales[0]");
        int rank = axes(j, ms);
        JsonArray datasets = j.array(j.required(ms, "multiscales[0].datasets", "datasets"), "multiscales[0].datasets");
        if (datasets.isEmpty() || datasets.size() > MAX_LEVELS) {
            throw j.bad(
                    "multiscales[0].datasets", "has " + datasets.size() + " levels; 1 to " + MAX_LEVELS + " expected");
        }
        List<Level> levels = new ArrayList<>();
        for (int l = 0; l < datasets.size(); l++) {
            String field = "multiscales[0].datasets[" + l + "]";
            JsonObject d = j.object(datasets.get(l), field);
            String path =
                    StoreKey.check(store.location(), j.string(j.required(d, field + ".path", "path"), field + ".path"));
            ZarrArray array = ZarrArray.open(store, path);
            int r = array.metadata().rank();
            if (rank > 0 && r != rank) throw j.bad(field, "has " + r + " axes, the multiscales' axes " + rank);
            double[] t = transforms(j, d.get("coordinateTransformations"), field + ".coordinateTransformations", r);
            double[] outer =
                    transforms(j, ms.get("coordinateTransformations"), "multiscales[0].coordinateTransformations", r);
            // the multiscale's own transform applies after the level's: x' = S_m (S_d x + t_d) + t_m
            double[] scale = new double[3], translation = new double[3];
            for (int a = 0; a < 3; a++) {
                int at = r - 1 - a; // x is the last axis
                scale[a] = outer[at] * t[at];
                translation[a] = outer[at] * t[r + at] + outer[r + at];
            }
            levels.add(new Level(path, array, scale, translation));
        }
        return new OmeZarr(store, levels, slope, intercept, range);
    }

    /** The physical range {@link #WINDOW}'s {@code min} and {@code max} state, rescaled; empty where they are absent. */
    private static Optional<ValueRange> window(MetadataJson j, JsonObject root, double slope, double intercept)
            throws VolumeException {
        if (!root.has("omero")) return Optional.empty();
        JsonObject omero = j.object(root.get("omero"), "omero");
        if (!omero.has("channels")) return Optional.empty();
        JsonArray channels = j.array(omero.get("channels"), "omero.channels");
        if (channels.isEmpty()) return Optional.empty();
        JsonObject channel = j.object(channels.get(0), "omero.channels[0]");
        if (!channel.has("window")) return Optional.empty();
        JsonObject w = j.object(channel.get("window"), WINDOW);
        if (!w.has("min") || !w.has("max")) return Optional.empty();
        double lo = j.real(w.get("min"), WINDOW + ".min", false), hi = j.real(w.get("max"), WINDOW + ".max", false);
        if (hi < lo) throw j.bad(WINDOW, "has max " + hi + " below min " + lo);
        double a = slope * lo + intercept, b = slope * hi + intercept;
        return Optional.of(new ValueRange(Math.min(a, b), Math.max(a, b)));
    }

    /**
     * {@return the range of the physical values the store states ({@code omero.channels[0].window}'s {@code min} and
     * {@code max}, rescaled), or empty where it states none}
     */
    public Optional<ValueRange> valueRange() {
        return valueRange;
    }

    /** {@return the rescale slope to physical values ({@code tiger-rescale}; 1 without one)} */
    public double slope() {
        return slope;
    }

    /** {@return the rescale intercept (0 without one)} */
    public double intercept() {
        return intercept;
    }

    /** {@return the number of levels, at least 1} */
    public int levelCount() {
        return levels.size();
    }

    /**
     * {@return level {@code n}, 0 the finest}
     * @param n the level
     */
    public Level level(int n) {
        if (n < 0 || n >= levels.size()) {
            throw new VolumeException(
                    store.location(), "has levels 0 to " + (levels.size() - 1) + ", not " + n + " (--level N)", null);
        }
        return levels.get(n);
    }

    /**
     * Reads level {@code n} whole, its spacing from its scale and the image's rescale.
     * @param n the level
     * @return the volume
     * @throws VolumeException when the level does not exist, exceeds a volume, or a chunk cannot be read
     */
    public Volume readVolume(int n) throws VolumeException {
        Level level = level(n);
        return level.array().readVolume(level.scale()[0], level.scale()[1], level.scale()[2], slope, intercept);
    }

    /** The number of axes the multiscales names, 0 when it names none (versions before 0.4). */
    private static int axes(MetadataJson j, JsonObject ms) {
        if (!ms.has("axes")) return 0;
        JsonArray axes = j.array(ms.get("axes"), "multiscales[0].axes");
        int rank = axes.size();
        if (rank < 3 || rank > ArrayMetadata.MAX_RANK)
            throw j.bad("multiscales[0].axes", "names " + rank + " axes; 3 to 5 expected");
        String[] zyx = {"z", "y", "x"};
        for (int a = 0; a < 3; a++) {
            String field = "multiscales[0].axes[" + (rank - 3 + a) + "]";
            JsonElement axis = axes.get(rank - 3 + a);
            String name = axis.isJsonObject()
                    ? j.string(j.required(axis.getAsJsonObject(), field + ".name", "name"), field + ".name")
                    : j.string(axis, field);
            JsonElement type = axis.isJsonObject() ? axis.getAsJsonObject().get("type") : null;
            boolean space = type == null
                    || type.isJsonNull()
                    || j.string(type, field + ".type").equals("space");
            if (!space || !name.toLowerCase(Locale.ROOT).equals(zyx[a])) {
                throw j.bad(field, "is " + axis + "; Tiger reads the last three axes as the spatial z, y, x");
            }
        }
        return rank;
    }

    /**
     * A transformation list as {scale per axis, translation per axis}: one {@code scale} entry, then at most one
     * {@code translation}.
     */
    private static double[] transforms(MetadataJson j, JsonElement e, String field, int rank) {
        if (e == null || e.isJsonNull()) return identity(rank);
        JsonArray list = j.array(e, field);
        if (list.isEmpty() || list.size() > 2) throw j.bad(field, "must hold a scale and at most one translation");
        double[] scale = vector(j, list.get(0), field + "[0]", "scale", rank, true);
        double[] translation = list.size() == 2
                ? vector(j, list.get(1), field + "[1]", "translation", scale.length, false)
                : new double[scale.length];
        double[] both = new double[2 * scale.length];
        System.arraycopy(scale, 0, both, 0, scale.length);
        System.arraycopy(translation, 0, both, scale.length, scale.length);
        return both;
    }

    private static double[] vector(
            MetadataJson j, JsonElement e, String field, String type, int rank, boolean positive) {
        JsonObject t = j.object(e, field);
        String kind = j.string(j.required(t, field + ".type", "type"), field + ".type");
        if (!kind.equals(type)) throw j.bad(field + ".type", "is '" + kind + "', '" + type + "' expected here");
        JsonArray values = j.array(j.required(t, field + "." + type, type), field + "." + type);
        int n = values.size();
        if (n != rank) throw j.bad(field + "." + type, "has " + n + " entries; one per axis (" + rank + ") expected");
        double[] v = new double[n];
        for (int a = 0; a < n; a++) v[a] = j.real(values.get(a), field + "." + type + "[" + a + "]", positive);
        return v;
    }

    private static double[] identity(int rank) {
        double[] t = new double[2 * rank];
        java.util.Arrays.fill(t, 0, rank, 1);
        return t;
    }
}
