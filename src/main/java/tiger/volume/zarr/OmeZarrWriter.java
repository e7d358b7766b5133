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
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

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
     * One level's grid and voxel size, for writing a pyramid chunk by chunk.
     *
     * @param nx the size along x, in voxels
     * @param ny the size along y
     * @param nz the size along z
     * @param sx the voxel size along x
     * @param sy along y
     * @param sz along z
     */
    public record Level(int nx, int ny, int nz, double sx, double sy, double sz) {
        /**
         * {@return the grid of {@code v}}
         *
         * @param v a volume
         */
        public static Level of(Volume v) {
            return new Level(v.nx(), v.ny(), v.nz(), v.sx(), v.sy(), v.sz());
        }

        /** {@return the next coarser level, as {@link Halving#halve} makes it} */
        public Level halved() {
            return new Level(
                    Halving.halved(nx),
                    Halving.halved(ny),
                    Halving.halved(nz),
                    nx == 1 ? sx : 2 * sx,
                    ny == 1 ? sy : 2 * sy,
                    nz == 1 ? sz : 2 * sz);
        }

        /** {@return the chunk size along x, y, z: {@link #CHUNK}, or less along a shorter axis} */
        public int[] chunk() {
            return new int[] {Math.min(CHUNK, nx), Math.min(CHUNK, ny), Math.min(CHUNK, nz)};
        }
    }

    /**
     * {@return the levels of a pyramid over {@code finest}: it, then halvings until the largest side is at most
     * {@link #CHUNK}}
     *
     * @param finest level 0
     */
    public static List<Level> levels(Level finest) {
        List<Level> levels = new ArrayList<>(List.of(finest));
        int count = Halving.levelSizes(new int[] {finest.nx(), finest.ny(), finest.nz()}, CHUNK).length;
        while (levels.size() < count) levels.add(levels.get(levels.size() - 1).halved());
        return levels;
    }

    /**
     * {@return the pyramid of {@code v}: {@code v} itself, then halvings until its largest side is at most {@link #CHUNK}}
     * @param v the finest level
     */
    public static List<Volume> pyramid(Volume v) {
        List<Volume> levels = new ArrayList<>(List.of(v));
        for (int l = levels(Level.of(v)).size(); l > 1; l--) levels.add(Halving.halve(levels.get(levels.size() - 1)));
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
        List<Volume> levels = pyramid(v);
        List<Level> grids = new ArrayList<>();
        for (Volume l : levels) grids.add(Level.of(l));
        double a = (v.min() - v.intercept()) / v.slope(), b = (v.max() - v.intercept()) / v.slope();
        writeMetadata(out, grids, v.type(), v.slope(), v.intercept(), new ValueRange(Math.min(a, b), Math.max(a, b)));
        for (int l = 0; l < levels.size(); l++) writeChunks(out, l, levels.get(l));
        return levels;
    }

    /**
     * Starts a pyramid to be written chunk by chunk: creates the folder {@code out}, which must not exist yet, with
     * its group, its {@code multiscales} attributes and every level's {@code .zarray}; no chunk yet, so every
     * chunk reads as the fill value 0 until {@link #writeChunk} writes it.
     *
     * @param out the store folder to create
     * @param levels the levels, finest first, each the halving of the one before
     * @param type the voxel type
     * @param slope the rescale slope to physical values, kept in {@code tiger-rescale} unless 1
     * @param intercept the rescale intercept, kept unless 0 (or the slope is not 1)
     * @throws VolumeException when {@code out} exists or cannot be written
     */
    public static void writeMetadata(Path out, List<Level> levels, VoxelType type, double slope, double intercept)
            throws VolumeException {
        writeMetadata(out, levels, type, slope, intercept, null);
    }

    /**
     * {@link #writeMetadata(Path, List, VoxelType, double, double)} for data whose range is known: the stored values'
     * range is kept as {@code omero.channels[0].window}'s {@code min} and {@code max} (and its {@code start} and
     * {@code end}), so that a reader streaming the store normalizes as the volume in memory would.
     *
     * @param out the store folder to create
     * @param levels the levels, finest first, each the halving of the one before
     * @param type the voxel type
     * @param slope the rescale slope to physical values, kept in {@code tiger-rescale} unless 1
     * @param intercept the rescale intercept, kept unless 0 (or the slope is not 1)
     * @param stored the range of the stored values, or null where it is not known
     * @throws VolumeException when {@code out} exists or cannot be written
     */
    public static void writeMetadata(
            Path out, List<Level> levels, VoxelType type, double slope, double intercept, ValueRange stored)
            throws VolumeException {
        if (Files.exists(out)) throw new VolumeException(out, "exists already; give --out a new folder");
        try {
            Files.createDirectories(out);
            write(out.resolve(".zgroup"), "{\"zarr_format\":2}");
            write(
                    out.resolve(".zattrs"),
                    attributes(levels, slope, intercept, stored).toString());
            for (int l = 0; l < levels.size(); l++) {
                Path dir = out.resolve(Integer.toString(l));
                Files.createDirectories(dir);
                write(dir.resolve(".zarray"), arrayMetadata(levels.get(l), type).toString());
            }
        } catch (IOException e) {
            throw new VolumeException(out, "cannot write: " + e, e);
        }
    }

    /**
     * Writes one chunk of a level started by {@link #writeMetadata}, zlib-compressed; a chunk that is all zero is
     * left out, as the fill value reads it back. Chunks may be written from several threads at once.
     *
     * @param out the store folder
     * @param level the level
     * @param kz the chunk's index along z
     * @param ky along y
     * @param kx along x
     * @param chunk the chunk's voxels, whole (padding included at the far edges), little-endian, x fastest
     * @return the bytes written, 0 for a chunk left out
     * @throws VolumeException when the chunk cannot be written
     */
    public static long writeChunk(Path out, int level, int kz, int ky, int kx, byte[] chunk) throws VolumeException {
        boolean zero = true;
        for (byte b : chunk) zero &= b == 0;
        if (zero) return 0;
        Path file = out.resolve(level + "/" + kz + "." + ky + "." + kx);
        byte[] stored = Codec.zlib(chunk);
        try {
            Files.write(file, stored);
        } catch (IOException e) {
            throw new VolumeException(file, "cannot write: " + e, e);
        }
        return stored.length;
    }

    private static JsonObject attributes(List<Level> levels, double slope, double intercept, ValueRange stored) {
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
        double tx = 0, ty = 0, tz = 0;
        for (int l = 0; l < levels.size(); l++) {
            Level v = levels.get(l);
            if (l > 0) { // a coarse voxel's centre lies half a finer voxel beyond the finer block's first centre
                Level finer = levels.get(l - 1);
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
        if (slope != 1 || intercept != 0) {
            JsonObject rescale = new JsonObject();
            rescale.addProperty("slope", slope);
            rescale.addProperty("intercept", intercept);
            root.add(OmeZarr.RESCALE, rescale);
        }
        if (stored != null) {
            JsonObject window = new JsonObject();
            window.addProperty("min", stored.lo());
            window.addProperty("max", stored.hi());
            window.addProperty("start", stored.lo());
            window.addProperty("end", stored.hi());
            JsonObject channel = new JsonObject();
            channel.add("window", window);
            JsonArray channels = new JsonArray();
            channels.add(channel);
            JsonObject omero = new JsonObject();
            omero.add("channels", channels);
            root.add("omero", omero);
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

    private static JsonObject arrayMetadata(Level level, VoxelType type) {
        int[] c = level.chunk();
        JsonObject a = new JsonObject();
        a.addProperty("zarr_format", 2);
        a.add("shape", ints(level.nz(), level.ny(), level.nx()));
        a.add("chunks", ints(c[2], c[1], c[0]));
        int bytes = type.bytes();
        a.addProperty(
                "dtype", (bytes == 1 ? "|" : "<") + (type.isInteger() ? type.isSigned() ? "i" : "u" : "f") + bytes);
        JsonObject zlib = new JsonObject();
        zlib.addProperty("id", "zlib");
        zlib.addProperty("level", 6);
        a.add("compressor", zlib);
        a.addProperty("fill_value", 0);
        a.addProperty("order", "C");
        a.add("filters", JsonNull.INSTANCE);
        return a;
    }

    /** Writes every chunk of level {@code level}, the volume {@code v}. */
    private static void writeChunks(Path out, int level, Volume v) throws VolumeException {
        int[] c = Level.of(v).chunk();
        int cx = c[0], cy = c[1], cz = c[2], bytes = v.type().bytes();
        ByteBuffer data = v.data();
        int gx = (v.nx() + cx - 1) / cx, gy = (v.ny() + cy - 1) / cy, gz = (v.nz() + cz - 1) / cz;
        for (int kz = 0; kz < gz; kz++) {
            for (int ky = 0; ky < gy; ky++) {
                for (int kx = 0; kx < gx; kx++) {
                    byte[] chunk = new byte[cx * cy * cz * bytes];
                    int x0 = kx * cx, y0 = ky * cy, z0 = kz * cz;
                    int w = Math.min(cx, v.nx() - x0), h = Math.min(cy, v.ny() - y0), d = Math.min(cz, v.nz() - z0);
                    for (int z = 0; z < d; z++) {
                        for (int y = 0; y < h; y++) {
                            int to = ((z * cy + y) * cx) * bytes;
                            data.get((int) (v.index(x0, y0 + y, z0 + z) * bytes), chunk, to, w * bytes);
                        }
                    }
                    writeChunk(out, level, kz, ky, kx, chunk);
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
