package tiger.volume.zarr;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.DeflaterOutputStream;
import java.util.zip.GZIPOutputStream;
import tiger.volume.VoxelType;

/**
 * Writes Zarr v2 arrays for the tests, independently of {@link OmeZarrWriter}: any dtype, byte order and codec, the
 * voxels from a function of (x, y, z), chunks left out on request.
 */
final class ZarrFixture {
    /** A voxel's value from its position. */
    interface Field {
        double at(int x, int y, int z);
    }

    private ZarrFixture() {}

    /** The stored value of voxel (x, y, z) of {@code type}: {@code f} wrapped into the type's range, as a cast does. */
    static double stored(VoxelType type, Field f, int x, int y, int z) {
        double v = f.at(x, y, z);
        switch (type) {
            case UINT8:
                return (long) v & 0xFF;
            case INT8:
                return (byte) (long) v;
            case UINT16:
                return (long) v & 0xFFFF;
            case INT16:
                return (short) (long) v;
            case UINT32:
                return (long) v & 0xFFFFFFFFL;
            case INT32:
                return (int) (long) v;
            case FLOAT32:
                return (float) v;
            default:
                return v;
        }
    }

    /**
     * Writes an array of shape (nz, ny, nx) and chunks (cz, cy, cx) under {@code dir}.
     * @param compressor the compressor's JSON ("null", {"id":"zlib"}, ...)
     * @param skip chunk keys not to write
     */
    static void write(
            Path dir,
            String dtype,
            VoxelType type,
            String compressor,
            int[] shape,
            int[] chunks,
            double fill,
            Field f,
            String... skip) {
        try {
            Files.createDirectories(dir);
            Files.writeString(
                    dir.resolve(".zarray"),
                    "{\"zarr_format\":2,\"shape\":[" + shape[0] + "," + shape[1] + ","
                            + shape[2] + "],\"chunks\":[" + chunks[0] + "," + chunks[1] + "," + chunks[2]
                            + "],\"dtype\":\"" + dtype
                            + "\",\"compressor\":" + compressor + ",\"fill_value\":"
                            + (type.isInteger()
                                    ? Long.toString((long) fill)
                                    : Double.isFinite(fill) ? Double.toString(fill) : "\"" + fill + "\"")
                            + ",\"order\":\"C\",\"filters\":null}");
            ByteOrder order = dtype.charAt(0) == '>' ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN;
            for (int kz = 0; kz * chunks[0] < shape[0]; kz++) {
                for (int ky = 0; ky * chunks[1] < shape[1]; ky++) {
                    for (int kx = 0; kx * chunks[2] < shape[2]; kx++) {
                        String key = kz + "." + ky + "." + kx;
                        if (java.util.Arrays.asList(skip).contains(key)) continue;
                        ByteBuffer b = ByteBuffer.allocate(chunks[0] * chunks[1] * chunks[2] * type.bytes())
                                .order(order);
                        for (int z = 0; z < chunks[0]; z++) {
                            for (int y = 0; y < chunks[1]; y++) {
                                for (int x = 0; x < chunks[2]; x++) {
                                    put(
                                            b,
                                            type,
                                            stored(
                                                    type,
                                                    f,
                                                    kx * chunks[2] + x,
                                                    ky * chunks[1] + y,
                                                    kz * chunks[0] + z));
                                }
                            }
                        }
                        Files.write(dir.resolve(key), encode(compressor, b.array()));
                    }
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static byte[] encode(String compressor, byte[] raw) throws IOException {
        if (compressor.equals("null")) return raw;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (var z = compressor.contains("gzip") ? new GZIPOutputStream(out) : new DeflaterOutputStream(out)) {
            z.write(raw);
        }
        return out.toByteArray();
    }

    private static void put(ByteBuffer b, VoxelType type, double v) {
        switch (type) {
            case UINT8:
            case INT8:
                b.put((byte) (long) v);
                break;
            case UINT16:
            case INT16:
                b.putShort((short) (long) v);
                break;
            case UINT32:
            case INT32:
                b.putInt((int) (long) v);
                break;
            case FLOAT32:
                b.putFloat((float) v);
                break;
            default:
                b.putDouble(v);
        }
    }

    static void text(Path file, String s) {
        try {
            Files.createDirectories(file.getParent());
            Files.write(file, s.getBytes(StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
