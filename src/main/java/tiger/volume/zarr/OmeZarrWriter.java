package tiger.volume.zarr;

import com.google.gson.JsonArray;
import com.google.gson.JsonNull;
import com.google.gson.JsonObject;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * Writes a volume as an OME-Zarr v2 pyramid (multiscales version 0.4): level 0 the volume as stored, each further
 * level its {@link Halving} until the largest side is at most {@link #CHUNK}; chunks of {@code CHUNK}³ voxels
 * (smaller along a shorter axis), zlib-compressed, little-endian, C order; chunks that are all zero are left out
 * (the fill value reads them back); scale and translation transforms place every level's voxel centres in the
 * volume's physical frame. A rescale other than the identity is kept in a {@code tiger-rescale} attribute.
 */
public final class OmeZarrWriter {
    /** The chunk side, and the largest side of the coarsest level. */
    public static final int CHUNK = 64;

    private OmeZarrWriter() {}

    /**
     * {@return the pyramid of {@code v}: {@code v} itself, then halvings until its largest side is at most {@link #CHUNK}}
     * @param v the finest level
     */
    public static List<Volume> pyramid(Volume v) {
        List<Volume> levels = new ArrayList<>(List.of(v));
        for (Volume l = v; Math.max(l.nx(), Math.max(l.ny(), l.nz())) > CHUNK; ) {
            l = Halving.halve(l);
            levels.add(l);
        }
        return levels;
    }

    /**
     * Writes the pyramid of {@code v} into the folder {@code out}, which must not exist yet.
     * @param v the volume
     * @param out the store folder to create, by convention named {@code *.ome.zarr}
     * @return the levels written, finest first
     * @throws VolumeException when {@code out} exists or cannot be written
     */
    public static List<Volume> write(Volume v, Path out) throws VolumeException {
        if (Files.exists(out)) throw new VolumeException(out, "exists already; give --out a new folder");
        List<Volume> levels = pyramid(v);
        try {
            Files.createDirectories(out);
            write(out.resolve(".zgroup"), "{\"zarr_format\":2}");
            write(out.resolve(".zattrs"), attributes(levels).toString());
            for (int l = 0; l < levels.size(); l++) writeArray(levels.get(l), out.resolve(Integer.toString(l)));
        } catch (IOException e) {
            throw new VolumeException(out, "cannot write: " + e, e);
        }
        return levels;
    }

    private static JsonObject attributes(List<Volume> levels) {
        JsonObject ms = new JsonObject();
        ms.addProperty("version", "0.4");
        ms.addProperty("name", "tiger");
        ms.addProperty("type", "mean of 2x2x2 blocks");
        JsonArray axes = new JsonArray();
        for (String name : new String[] {"z", "y", "x"}) {
            JsonObject axis = new JsonObject();
            axis.addProperty("name", name);
            axis.addProperty("type", "space");
            axes.add(axis);
        }
        ms.add("axes", axes);
        JsonArray datasets = new JsonArray();
        Volume finest = levels.get(0);
        double tx = 0, ty = 0, tz = 0;
        for (int l = 0; l < levels.size(); l++) {
            Volume v = levels.get(l);
            if (l > 0) { // a coarse voxel's centre lies half a finer voxel beyond the finer block's first centre
                Volume finer = levels.get(l - 1);
                tx += v.nx() == finer.nx() ? 0 : finer.sx() / 2;
                ty += v.ny() == finer.ny() ? 0 : finer.sy() / 2;
                tz += v.nz() == finer.nz() ? 0 : finer.sz() / 2;
            }
            JsonObject d = new JsonObject();
            d.addProperty("path", Integer.toString(l));
            JsonArray transforms = new JsonArray();
            transforms.add(transform("scale", v.sz(), v.sy(), v.sx()));
            transforms.add(transform("translation", tz, ty, tx));
            d.add("coordinateTransformations", transforms);
            datasets.add(d);
        }
        ms.add("datasets", datasets);
        JsonArray all = new JsonArray();
        all.add(ms);
        JsonObject root = new JsonObject();
        root.add("multiscales", all);
        if (finest.slope() != 1 || finest.intercept() != 0) {
            JsonObject rescale = new JsonObject();
            rescale.addProperty("slope", finest.slope());
            rescale.addProperty("intercept", finest.intercept());
            root.add(OmeZarr.RESCALE, rescale);
        }
        return root;
    }

    private static JsonObject transform(String type, double z, double y, double x) {
        JsonObject t = new JsonObject();
        t.addProperty("type", type);
        JsonArray values = new JsonArray();
        values.add(z);
        values.add(y);
        values.add(x);
        t.add(type, values);
        return t;
    }

    private static void writeArray(Volume v, Path dir) throws IOException {
        int cx = Math.min(CHUNK, v.nx()), cy = Math.min(CHUNK, v.ny()), cz = Math.min(CHUNK, v.nz());
        JsonObject a = new JsonObject();
        a.addProperty("zarr_format", 2);
        a.add("shape", ints(v.nz(), v.ny(), v.nx()));
        a.add("chunks", ints(cz, cy, cx));
        int bytes = v.type().bytes();
        a.addProperty(
                "dtype",
                (bytes == 1 ? "|" : "<") + (v.type().isInteger() ? v.type().isSigned() ? "i" : "u" : "f") + bytes);
        JsonObject zlib = new JsonObject();
        zlib.addProperty("id", "zlib");
        zlib.addProperty("level", 6);
        a.add("compressor", zlib);
        a.addProperty("fill_value", 0);
        a.addProperty("order", "C");
        a.add("filters", JsonNull.INSTANCE);
        Files.createDirectories(dir);
        write(dir.resolve(".zarray"), a.toString());
        ByteBuffer data = v.data();
        int gx = (v.nx() + cx - 1) / cx, gy = (v.ny() + cy - 1) / cy, gz = (v.nz() + cz - 1) / cz;
        for (int kz = 0; kz < gz; kz++) {
            for (int ky = 0; ky < gy; ky++) {
                for (int kx = 0; kx < gx; kx++) {
                    byte[] chunk = new byte[cx * cy * cz * bytes];
                    int x0 = kx * cx, y0 = ky * cy, z0 = kz * cz;
                    int w = Math.min(cx, v.nx() - x0), h = Math.min(cy, v.ny() - y0), d = Math.min(cz, v.nz() - z0);
                    boolean zero = true;
                    for (int z = 0; z < d; z++) {
                        for (int y = 0; y < h; y++) {
                            int to = ((z * cy + y) * cx) * bytes;
                            data.get((int) (v.index(x0, y0 + y, z0 + z) * bytes), chunk, to, w * bytes);
                        }
                    }
                    for (byte b : chunk) zero &= b == 0;
                    if (!zero) Files.write(dir.resolve(kz + "." + ky + "." + kx), Codec.zlib(chunk));
                }
            }
        }
    }

    private static JsonArray ints(int... values) {
        JsonArray a = new JsonArray();
        for (int v : values) a.add(v);
        return a;
    }

    private static void write(Path file, String text) throws IOException {
        Files.write(file, text.getBytes(StandardCharsets.UTF_8));
    }
}
