package tiger.volume.zarr;

import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import java.nio.ByteOrder;
import java.util.Locale;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * A Zarr v2 array's {@code .zarray}, validated: a 3D array (or one with leading axes of size 1, such as OME-Zarr's
 * t and c), C order, no filters, a compressor Tiger decodes, a dtype that is a {@link VoxelType}, and a size whose
 * chunks fit {@link #MAX_CHUNK_BYTES}. Sizes are given x, y, z (the array's last axis is x).
 *
 * @param nx the size along x (the last axis), in voxels
 * @param ny the size along y
 * @param nz the size along z
 * @param cx the chunk size along x
 * @param cy the chunk size along y
 * @param cz the chunk size along z
 * @param rank the array's number of axes, 3 or more
 * @param type the voxel type
 * @param order the byte order of stored multi-byte voxels
 * @param codec how chunks are compressed
 * @param fill the value of voxels in unwritten chunks
 * @param separator what separates a chunk key's indices, {@code .} or {@code /}
 */
public record ArrayMetadata(
        int nx,
        int ny,
        int nz,
        int cx,
        int cy,
        int cz,
        int rank,
        VoxelType type,
        ByteOrder order,
        Codec codec,
        double fill,
        String separator) {
    /** The most bytes one decoded chunk may hold: a 512³ uint8 or a 256×512² uint16 chunk. */
    public static final int MAX_CHUNK_BYTES = 1 << 27;
    /** The most bytes an array may hold: 1 PiB, far beyond any volume Tiger streams, yet checked. */
    public static final long MAX_ARRAY_BYTES = 1L << 50;
    /** The most axes an array may have (OME-Zarr has at most 5: t, c, z, y, x). */
    public static final int MAX_RANK = 5;

    /** {@return the bytes of one decoded chunk} */
    public int chunkBytes() {
        return cx * cy * cz * type.bytes();
    }

    /** {@return the number of chunks along x} */
    public int chunksX() {
        return ceilDiv(nx, cx);
    }

    /** {@return the number of chunks along y} */
    public int chunksY() {
        return ceilDiv(ny, cy);
    }

    /** {@return the number of chunks along z} */
    public int chunksZ() {
        return ceilDiv(nz, cz);
    }

    /** {@return the bytes of the whole array's voxels} */
    public long byteCount() {
        return (long) nx * ny * nz * type.bytes();
    }

    private static int ceilDiv(int n, int d) {
        return (int) ((n + (long) d - 1) / d);
    }

    /**
     * Parses and validates a {@code .zarray} document.
     * @param store where it was read, for messages
     * @param key its key
     * @param o the parsed document
     * @return the metadata
     * @throws VolumeException naming the store, key and field at fault
     */
    static ArrayMetadata parse(ZarrStore store, String key, JsonObject o) throws VolumeException {
        MetadataJson j = MetadataJson.of(store, key);
        if (j.integer(j.required(o, "zarr_format", "zarr_format"), "zarr_format", 0, 100) != 2) {
            throw j.bad("zarr_format", "is " + o.get("zarr_format") + "; Tiger reads Zarr version 2");
        }
        JsonArray shape = j.array(j.required(o, "shape", "shape"), "shape");
        int rank = shape.size();
        if (rank < 3 || rank > MAX_RANK) {
            throw j.bad(
                    "shape",
                    "has " + rank + " axes; Tiger reads volumes of 3 axes (z, y, x), or up to " + MAX_RANK
                            + " with the leading ones of size 1");
        }
        JsonArray chunks = j.array(j.required(o, "chunks", "chunks"), "chunks");
        if (chunks.size() != rank) throw j.bad("chunks", "has " + chunks.size() + " entries for " + rank + " axes");
        int[] n = new int[rank], c = new int[rank];
        for (int a = 0; a < rank; a++) {
            n[a] = (int) j.integer(shape.get(a), "shape[" + a + "]", 1, Integer.MAX_VALUE - 8);
            c[a] = (int) j.integer(chunks.get(a), "chunks[" + a + "]", 1, Integer.MAX_VALUE - 8);
            if (a < rank - 3 && (n[a] != 1 || c[a] != 1)) {
                throw j.bad(
                        "shape[" + a + "]",
                        "is " + n[a] + " (chunk " + c[a] + "); Tiger reads one time point"
                                + " and channel, so axes before z, y, x must have size 1");
            }
        }
        String dtype = j.string(j.required(o, "dtype", "dtype"), "dtype");
        VoxelType type = type(j, dtype);
        ByteOrder order = dtype.charAt(0) == '>' ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN;
        int nx = n[rank - 1], ny = n[rank - 2], nz = n[rank - 3];
        int cx = c[rank - 1], cy = c[rank - 2], cz = c[rank - 3];
        double chunkBytes = (double) cx * cy * cz * type.bytes();
        if (chunkBytes > MAX_CHUNK_BYTES) {
            throw j.bad(
                    "chunks",
                    "asks for chunks of " + (long) chunkBytes + " bytes, more than the " + MAX_CHUNK_BYTES
                            + " Tiger reads; rechunk the array smaller");
        }
        double arrayBytes = (double) nx * ny * nz * type.bytes();
        if (arrayBytes > MAX_ARRAY_BYTES) {
            throw j.bad(
                    "shape", "asks for " + arrayBytes + " bytes, more than the " + MAX_ARRAY_BYTES + " Tiger accepts");
        }
        String orderName = j.string(j.required(o, "order", "order"), "order");
        if (!orderName.equals("C"))
            throw j.bad("order", "is '" + orderName + "'; Tiger reads C order (x fastest) only");
        JsonElement filters = o.get("filters");
        if (filters != null
                && !filters.isJsonNull()
                && !(filters.isJsonArray() && filters.getAsJsonArray().isEmpty())) {
            throw j.bad("filters", "is " + filters + "; Tiger reads arrays without filters");
        }
        Codec codec = codec(j, store, o.get("compressor"));
        double fill = fill(j, o.get("fill_value"), type);
        JsonElement sep = o.get("dimension_separator");
        String separator = sep == null || sep.isJsonNull() ? "." : j.string(sep, "dimension_separator");
        if (!separator.equals(".") && !separator.equals("/")) {
            throw j.bad("dimension_separator", "is '" + separator + "'; Zarr v2 allows '.' or '/'");
        }
        return new ArrayMetadata(nx, ny, nz, cx, cy, cz, rank, type, order, codec, fill, separator);
    }

    private static VoxelType type(MetadataJson j, String dtype) {
        if (dtype.length() == 3 && "<>|".indexOf(dtype.charAt(0)) >= 0) {
            int bytes = dtype.charAt(2) - '0';
            VoxelType t = null;
            switch (dtype.charAt(1)) {
                case 'u':
                    t = bytes == 1
                            ? VoxelType.UINT8
                            : bytes == 2 ? VoxelType.UINT16 : bytes == 4 ? VoxelType.UINT32 : null;
                    break;
                case 'i':
                    t = bytes == 1
                            ? VoxelType.INT8
                            : bytes == 2 ? VoxelType.INT16 : bytes == 4 ? VoxelType.INT32 : null;
                    break;
                case 'f':
                    t = bytes == 4 ? VoxelType.FLOAT32 : bytes == 8 ? VoxelType.FLOAT64 : null;
                    break;
                default:
                    break;
            }
            boolean orderFits = t != null && (t.bytes() == 1 || dtype.charAt(0) != '|');
            if (orderFits) return t;
        }
        throw j.bad(
                "dtype", "is '" + dtype + "'; Tiger reads |u1 |i1 and <u2 <i2 <u4 <i4 <f4 <f8 (or > for big-endian)");
    }

    private static Codec codec(MetadataJson j, ZarrStore store, JsonElement e) {
        if (e == null || e.isJsonNull()) return Codec.NONE;
        JsonObject c = j.object(e, "compressor");
        String id =
                j.string(j.required(c, "compressor.id", "id"), "compressor.id").toLowerCase(Locale.ROOT);
        switch (id) {
            case "zlib":
                return Codec.ZLIB;
            case "gzip":
                return Codec.GZIP;
            case "blosc":
                throw j.bad(
                        "compressor",
                        "is blosc, which Tiger does not decode (no maintained pure-Java blosc"
                                + " decoder is on Maven Central); rewrite " + store.location()
                                + " with compressor zlib or"
                                + " gzip (numcodecs.Zlib in Python) or none");
            default:
                throw j.bad("compressor", "is '" + id + "'; Tiger decodes zlib, gzip or none");
        }
    }

    private static double fill(MetadataJson j, JsonElement e, VoxelType type) {
        if (e == null || e.isJsonNull()) return 0;
        if (e.isJsonPrimitive() && e.getAsJsonPrimitive().isString() && !type.isInteger()) {
            switch (e.getAsString()) {
                case "NaN":
                    return Double.NaN;
                case "Infinity":
                    return Double.POSITIVE_INFINITY;
                case "-Infinity":
                    return Double.NEGATIVE_INFINITY;
                default:
                    throw j.bad("fill_value", "is " + e + "; a float fill is a number, NaN, Infinity or -Infinity");
            }
        }
        if (!type.isInteger()) return j.real(e, "fill_value", false);
        long bits = 8L * type.bytes();
        long lo = type.isSigned() ? -(1L << (bits - 1)) : 0,
                hi = type.isSigned() ? (1L << (bits - 1)) - 1 : (1L << bits) - 1;
        return j.integer(e, "fill_value", lo, hi);
    }
}
