package tiger.volume.io;

import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * A vtk.js image folder: {@code index.json} describing a {@code vtkImageData} (extent, spacing, one point data
 * array) and the array's bytes in {@code <basepath>/<id>}, plain or gzip-compressed.
 */
final class VtkJsReader implements VolumeReader {
    private static final String INDEX = "index.json";
    private static final long MAX_INDEX_BYTES = 1 << 24;
    private static final Map<String, VoxelType> TYPES = Map.of(
            "Int8Array",
            VoxelType.INT8,
            "Uint8Array",
            VoxelType.UINT8,
            "Int16Array",
            VoxelType.INT16,
            "Uint16Array",
            VoxelType.UINT16,
            "Int32Array",
            VoxelType.INT32,
            "Uint32Array",
            VoxelType.UINT32,
            "Float32Array",
            VoxelType.FLOAT32,
            "Float64Array",
            VoxelType.FLOAT64);

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return Files.isRegularFile(path.resolve(INDEX))
                || (path.getFileName() != null && path.getFileName().toString().equals(INDEX));
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        Path index = Files.isDirectory(path) ? path.resolve(INDEX) : path;
        if (VolumeFiles.size(index) > MAX_INDEX_BYTES)
            throw new VolumeException(index, "is larger than an index can be");
        JsonObject image;
        try {
            image = JsonParser.parseString(Files.readString(index, StandardCharsets.UTF_8))
                    .getAsJsonObject();
        } catch (IOException e) {
            throw VolumeFiles.failure(index, e);
        } catch (RuntimeException e) {
            // Gson reports malformed JSON, and JSON that is not an object, with unchecked exceptions
            throw new VolumeException(index, "is not a JSON object: " + e.getMessage(), e);
        }
        if (!"vtkImageData".equals(text(index, image, "vtkClass")))
            throw new VolumeException(index, "describes no vtkImageData");
        JsonObject array = object(index, first(index, object(index, image, "pointData"), "arrays"), "data");
        String typeName = text(index, array, "dataType");
        VoxelType type = TYPES.get(typeName);
        if (type == null) throw new VolumeException(index, "dataType " + typeName + " is not supported");
        if (number(index, array, "numberOfComponents", 1) != 1)
            throw new VolumeException(index, "array has several components");
        long[] extent = new long[6];
        for (int n = 0; n < 6; n++) extent[n] = (long) element(index, image, "extent", n);
        double[] spacing = new double[3];
        for (int n = 0; n < 3; n++)
            spacing[n] = image.has("spacing") ? Math.abs(element(index, image, "spacing", n)) : 1;
        VoxelGrid grid = VoxelGrid.checked(
                index,
                VoxelGrid.extentPoints(extent[0], extent[1]),
                VoxelGrid.extentPoints(extent[2], extent[3]),
                VoxelGrid.extentPoints(extent[4], extent[5]),
                type,
                spacing[0],
                spacing[1],
                spacing[2]);
        if (number(index, array, "size", -1) != grid.voxelCount()) {
            throw new VolumeException(
                    index,
                    "array size " + array.get("size") + " does not match the extent's " + grid.voxelCount()
                            + " points");
        }
        JsonObject ref = object(index, array, "ref");
        ByteOrder order =
                "BigEndian".equals(text(index, ref, "encode")) ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN;
        Path data = dataFile(index, text(index, ref, "basepath"), text(index, ref, "id"));
        return VoxelSource.headerless(index, grid, order, List.of(DataPart.sniffed(data)))
                .read(options);
    }

    /** The array's file, {@code <id>} or {@code <id>.gz} as vtk.js writes it. */
    private static Path dataFile(Path index, String basepath, String id) throws VolumeException {
        try {
            Path plain = index.resolveSibling(basepath).resolve(id);
            Path gzip = plain.resolveSibling(id + ".gz");
            if (Files.isRegularFile(gzip)) return gzip;
            if (Files.isRegularFile(plain)) return plain;
            throw new VolumeException(index, "array data " + plain + "(.gz) is missing");
        } catch (InvalidPathException e) {
            throw new VolumeException(index, "array reference " + basepath + "/" + id + " is not a valid path", e);
        }
    }

    private static JsonElement member(Path index, JsonObject object, String name) throws VolumeException {
        JsonElement member = object.get(name);
        if (member == null || member.isJsonNull()) throw new VolumeException(index, "has no '" + name + "'");
        return member;
    }

    private static JsonObject object(Path index, JsonObject object, String name) throws VolumeException {
        JsonElement member = member(index, object, name);
        if (!member.isJsonObject()) throw new VolumeException(index, "'" + name + "' is not an object");
        return member.getAsJsonObject();
    }

    private static JsonObject first(Path index, JsonObject object, String name) throws VolumeException {
        JsonElement member = member(index, object, name);
        if (!member.isJsonArray()
                || member.getAsJsonArray().isEmpty()
                || !member.getAsJsonArray().get(0).isJsonObject()) {
            throw new VolumeException(index, "'" + name + "' holds no object");
        }
        return member.getAsJsonArray().get(0).getAsJsonObject();
    }

    private static String text(Path index, JsonObject object, String name) throws VolumeException {
        JsonElement member = member(index, object, name);
        if (!member.isJsonPrimitive()) throw new VolumeException(index, "'" + name + "' is not text");
        return member.getAsString();
    }

    private static double number(Path index, JsonObject object, String name, double absent) throws VolumeException {
        if (!object.has(name)) return absent;
        JsonElement member = member(index, object, name);
        if (!member.isJsonPrimitive() || !member.getAsJsonPrimitive().isNumber()) {
            throw new VolumeException(index, "'" + name + "' is not a number");
        }
        return member.getAsDouble();
    }

    private static double element(Path index, JsonObject object, String name, int n) throws VolumeException {
        JsonElement member = member(index, object, name);
        if (!member.isJsonArray()
                || member.getAsJsonArray().size() <= n
                || !member.getAsJsonArray().get(n).isJsonPrimitive()
                || !member.getAsJsonArray().get(n).getAsJsonPrimitive().isNumber()) {
            throw new VolumeException(index, "'" + name + "' does not hold number " + n);
        }
        return member.getAsJsonArray().get(n).getAsDouble();
    }
}
