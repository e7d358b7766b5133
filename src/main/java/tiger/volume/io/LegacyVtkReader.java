package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Legacy VTK {@code .vtk} files of {@code DATASET STRUCTURED_POINTS} in {@code BINARY} (always big-endian): reads
 * the first {@code SCALARS} array of the point data, skipping vector, normal and tensor arrays before it.
 */
final class LegacyVtkReader implements VolumeReader {
    private static final String MAGIC = "# vtk DataFile";
    private static final Map<String, VoxelType> SCALAR_TYPES = Map.of(
            "unsigned_char",
            VoxelType.UINT8,
            "char",
            VoxelType.INT8,
            "signed_char",
            VoxelType.INT8,
            "unsigned_short",
            VoxelType.UINT16,
            "short",
            VoxelType.INT16,
            "unsigned_int",
            VoxelType.UINT32,
            "int",
            VoxelType.INT32,
            "float",
            VoxelType.FLOAT32,
            "double",
            VoxelType.FLOAT64);
    /** Bytes per value of every type, for skipping arrays that come before the scalars. */
    private static final Map<String, Integer> TYPE_BYTES = Map.ofEntries(
            Map.entry("unsigned_char", 1),
            Map.entry("char", 1),
            Map.entry("signed_char", 1),
            Map.entry("unsigned_short", 2),
            Map.entry("short", 2),
            Map.entry("unsigned_int", 4),
            Map.entry("int", 4),
            Map.entry("unsigned_long", 8),
            Map.entry("long", 8),
            Map.entry("vtktypeint64", 8),
            Map.entry("vtktypeuint64", 8),
            Map.entry("float", 4),
            Map.entry("double", 8));
    /** Components of the attribute arrays that may precede the scalars. */
    private static final Map<String, Integer> SKIPPED_ATTRIBUTES = Map.of("VECTORS", 3, "NORMALS", 3, "TENSORS", 9);
    /** The structured points keywords whose values are kept. */
    private static final Set<String> GEOMETRY = Set.of("DIMENSIONS", "SPACING", "ASPECT_RATIO", "ORIGIN", "POINT_DATA");

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name =
                path.getFileName() == null ? "" : path.getFileName().toString().toLowerCase(Locale.ROOT);
        return new String(head, StandardCharsets.ISO_8859_1).startsWith(MAGIC) || name.endsWith(".vtk");
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        HeaderFields fields = new HeaderFields(path);
        VoxelType type;
        long dataOffset;
        try (InputStream in = VolumeFiles.open(path)) {
            AsciiHeader header = new AsciiHeader(path, in);
            String magic = header.readLine();
            if (magic == null || !magic.startsWith(MAGIC)) {
                throw new VolumeException(path, "does not start with '" + MAGIC + "'");
            }
            header.readLine();
            String format = nextLine(header, fields).trim();
            if (!format.equalsIgnoreCase("BINARY")) {
                throw fields.error("is in " + format + " format; only BINARY legacy VTK files are read");
            }
            type = scalarsHeader(header, fields);
            dataOffset = header.bytesRead();
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        long[] dims = fields.longs("DIMENSIONS", 3);
        double[] spacing = fields.text("SPACING").isPresent()
                ? fields.doubles("SPACING", 3)
                : fields.text("ASPECT_RATIO").isPresent() ? fields.doubles("ASPECT_RATIO", 3) : new double[] {1, 1, 1};
        VoxelGrid grid = VoxelGrid.checked(
                path,
                dims[0],
                dims[1],
                dims[2],
                type,
                Math.abs(spacing[0]),
                Math.abs(spacing[1]),
                Math.abs(spacing[2]));
        if (fields.longs("POINT_DATA", 1)[0] != grid.voxelCount()) {
            throw fields.error("POINT_DATA " + fields.required("POINT_DATA") + " does not match DIMENSIONS "
                    + fields.required("DIMENSIONS"));
        }
        DataPart scalars = new DataPart(path, dataOffset, Compression.NONE, 0);
        return VoxelSource.of(path, grid, ByteOrder.BIG_ENDIAN, List.of(scalars), 1, 0, false)
                .read(options);
    }

    /**
     * Reads keyword lines into {@code fields} up to the first SCALARS array and its lookup table line, leaving the
     * header at the array's first byte; returns the array's type.
     */
    private static VoxelType scalarsHeader(AsciiHeader header, HeaderFields fields) throws VolumeException {
        while (true) {
            String[] words = nextLine(header, fields).trim().split("\\s+", 2);
            String keyword = words[0].toUpperCase(Locale.ROOT), rest = words.length > 1 ? words[1] : "";
            if (keyword.equals("SCALARS")) {
                String[] scalars = rest.split("\\s+");
                VoxelType type = scalars.length >= 2 ? SCALAR_TYPES.get(scalars[1].toLowerCase(Locale.ROOT)) : null;
                if (type == null) {
                    throw fields.error("SCALARS '" + rest
                            + "' has no supported type (unsigned_char, char, unsigned_short, short or float)");
                }
                if (scalars.length > 2 && !scalars[2].equals("1")) {
                    throw fields.error("SCALARS '" + rest + "' has several components");
                }
                if (header.nextStartsWith("LOOKUP_TABLE")) header.readLine();
                return type;
            }
            if (SKIPPED_ATTRIBUTES.containsKey(keyword)) {
                skipArray(header, fields, keyword, rest);
            } else if (keyword.equals("DATASET")) {
                if (!rest.trim().equalsIgnoreCase("STRUCTURED_POINTS")) {
                    throw fields.error("holds a " + rest.trim() + " dataset; only STRUCTURED_POINTS are read");
                }
            } else if (GEOMETRY.contains(keyword)) {
                fields.put(keyword, rest);
            } else {
                throw fields.error(
                        "has '" + keyword + "' before any SCALARS of the point data; it is not supported there");
            }
        }
    }

    private static void skipArray(AsciiHeader header, HeaderFields fields, String keyword, String rest)
            throws VolumeException {
        String[] words = rest.split("\\s+");
        Integer bytes = words.length >= 2 ? TYPE_BYTES.get(words[1].toLowerCase(Locale.ROOT)) : null;
        if (bytes == null) throw fields.error(keyword + " '" + rest + "' has an unknown type");
        long points = fields.longs("POINT_DATA", 1)[0];
        if (points < 0 || points > VoxelGrid.MAX_BYTES) throw fields.error("POINT_DATA " + points + " is out of range");
        header.skip(points * SKIPPED_ATTRIBUTES.get(keyword) * bytes);
    }

    /** The next line that is not blank; a missing one is an error. */
    private static String nextLine(AsciiHeader header, HeaderFields fields) throws VolumeException {
        for (String line; (line = header.readLine()) != null; ) {
            if (!line.isBlank()) return line;
        }
        throw fields.error("ends before its SCALARS point data");
    }
}
