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
 * the first {@code SCALARS} array of the point data, skipping vector, normal, tensor and field arrays before it,
 * and any cell data (values per cell, between the points, which a volume of point samples does not hold) before
 * the point data.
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
    private static final Set<String> GEOMETRY = Set.of("DIMENSIONS", "SPACING", "ASPECT_RATIO", "ORIGIN");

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
            String format = nextLine(header, fields, null).trim();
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
        String section = null; // POINT_DATA or CELL_DATA, once one has started
        long values = 0; // the values per component of the section's arrays
        while (true) {
            String line = nextLine(header, fields, section);
            String[] words = line.trim().split("\\s+", 2);
            String keyword = words[0].toUpperCase(Locale.ROOT), rest = words.length > 1 ? words[1] : "";
            if (keyword.equals("POINT_DATA") || keyword.equals("CELL_DATA")) {
                section = keyword;
                values = count(fields, keyword, rest);
                if (section.equals("POINT_DATA")) fields.put(keyword, rest);
                else if (values != cells(fields)) {
                    throw fields.error("CELL_DATA " + values + " does not match DIMENSIONS "
                            + fields.required("DIMENSIONS") + " (cells between the points: " + cells(fields) + ")");
                }
            } else if (keyword.equals("SCALARS") && "CELL_DATA".equals(section)) {
                String[] scalars = rest.split("\\s+");
                long components = scalars.length > 2 ? count(fields, "SCALARS", scalars[2]) : 1;
                if (header.nextStartsWith("LOOKUP_TABLE")) header.readLine();
                skip(header, fields, values * components, keyword, rest);
            } else if (keyword.equals("FIELD") && section != null) {
                skipField(header, fields, rest);
            } else if (keyword.equals("SCALARS")) {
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
            } else if (SKIPPED_ATTRIBUTES.containsKey(keyword) && section != null) {
                skip(header, fields, values * SKIPPED_ATTRIBUTES.get(keyword), keyword, rest);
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

    /** The cells of the DIMENSIONS read so far: the product of each dimension less one (a flat one counts as 1). */
    private static long cells(HeaderFields fields) throws VolumeException {
        long cells = 1;
        for (long d : fields.longs("DIMENSIONS", 3)) {
            long f = Math.max(1, d - 1);
            cells = cells > Long.MAX_VALUE / f ? Long.MAX_VALUE : cells * f;
        }
        return cells;
    }

    /** Skips the binary data of an array of {@code values} values whose type is the second word of {@code rest}. */
    private static void skip(AsciiHeader header, HeaderFields fields, long values, String keyword, String rest)
            throws VolumeException {
        String[] words = rest.split("\\s+");
        Integer bytes = words.length >= 2 ? TYPE_BYTES.get(words[1].toLowerCase(Locale.ROOT)) : null;
        if (bytes == null) throw fields.error(keyword + " '" + rest + "' has an unknown type");
        if (values > VoxelGrid.MAX_BYTES) throw fields.error(keyword + " '" + rest + "' holds too many values");
        header.skip(values * bytes);
    }

    /** Skips a FIELD's arrays, each a line {@code name components tuples type} and its data. */
    private static void skipField(AsciiHeader header, HeaderFields fields, String rest) throws VolumeException {
        String[] words = rest.split("\\s+");
        long arrays = count(fields, "FIELD", words.length >= 2 ? words[1] : "");
        for (long a = 0; a < arrays; a++) {
            String array = nextLine(header, fields, "FIELD").trim();
            String[] parts = array.split("\\s+");
            if (parts.length != 4)
                throw fields.error("FIELD array '" + array + "' is not 'name components tuples type'");
            long components = count(fields, "FIELD", parts[1]), tuples = count(fields, "FIELD", parts[2]);
            if (tuples > VoxelGrid.MAX_BYTES / Math.max(1, components))
                throw fields.error("FIELD array '" + array + "' holds too many values");
            skip(header, fields, components * tuples, "FIELD array", parts[2] + " " + parts[3]);
        }
    }

    /** The count that {@code word} of a {@code keyword} line gives: a whole number, 0 to the largest volume's bytes. */
    private static long count(HeaderFields fields, String keyword, String word) throws VolumeException {
        String first = word.trim().split("\\s+")[0];
        try {
            long n = Long.parseLong(first);
            if (n >= 0 && n <= VoxelGrid.MAX_BYTES) return n;
        } catch (NumberFormatException e) {
            // reported below
        }
        throw fields.error(keyword + " '" + word.trim() + "' needs a count from 0 to " + VoxelGrid.MAX_BYTES);
    }

    /** The next line that is not blank; a missing one is an error, which says if only cell data came. */
    private static String nextLine(AsciiHeader header, HeaderFields fields, String section) throws VolumeException {
        for (String line; (line = header.readLine()) != null; ) {
            if (!line.isBlank()) return line;
        }
        if ("CELL_DATA".equals(section)) {
            throw fields.error("holds only cell data (CELL_DATA), no POINT_DATA SCALARS: a volume needs values at the"
                    + " grid's points, not in the cells between them");
        }
        throw fields.error("ends before its SCALARS point data");
    }
}
