package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import tiger.math.Mat4;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * NRRD, attached ({@code .nrrd}: the data follows the header's blank line) or detached ({@code .nhdr}: a
 * {@code data file} field names one file, a {@code pattern min max step} series or a {@code LIST}), with raw or
 * gzip encoding. Spacing comes from {@code spacings} or the lengths of {@code space directions}; NaN means 1.
 * Three-dimensional scalar data only; {@code line skip} is refused, {@code byte skip} (-1 too) honoured.
 */
final class NrrdReader implements VolumeReader {
    private static final Pattern MAGIC = Pattern.compile("NRRD000[1-5]");
    private static final Pattern VECTOR = Pattern.compile("\\(([^)]*)\\)");
    /** The patient spaces NRRD names, and the signs that turn each into RAS. */
    private static final Map<String, double[]> SPACE_FLIPS = Map.of(
            "right-anterior-superior",
            new double[] {1, 1, 1},
            "ras",
            new double[] {1, 1, 1},
            "left-anterior-superior",
            new double[] {-1, 1, 1},
            "las",
            new double[] {-1, 1, 1},
            "left-posterior-superior",
            new double[] {-1, -1, 1},
            "lps",
            new double[] {-1, -1, 1});

    private static final Map<String, VoxelType> TYPES = Map.ofEntries(
            Map.entry("signed char", VoxelType.INT8),
            Map.entry("int8", VoxelType.INT8),
            Map.entry("int8_t", VoxelType.INT8),
            Map.entry("uchar", VoxelType.UINT8),
            Map.entry("unsigned char", VoxelType.UINT8),
            Map.entry("uint8", VoxelType.UINT8),
            Map.entry("uint8_t", VoxelType.UINT8),
            Map.entry("short", VoxelType.INT16),
            Map.entry("short int", VoxelType.INT16),
            Map.entry("signed short", VoxelType.INT16),
            Map.entry("signed short int", VoxelType.INT16),
            Map.entry("int16", VoxelType.INT16),
            Map.entry("int16_t", VoxelType.INT16),
            Map.entry("ushort", VoxelType.UINT16),
            Map.entry("unsigned short", VoxelType.UINT16),
            Map.entry("unsigned short int", VoxelType.UINT16),
            Map.entry("uint16", VoxelType.UINT16),
            Map.entry("uint16_t", VoxelType.UINT16),
            Map.entry("int", VoxelType.INT32),
            Map.entry("signed int", VoxelType.INT32),
            Map.entry("int32", VoxelType.INT32),
            Map.entry("int32_t", VoxelType.INT32),
            Map.entry("uint", VoxelType.UINT32),
            Map.entry("unsigned int", VoxelType.UINT32),
            Map.entry("uint32", VoxelType.UINT32),
            Map.entry("uint32_t", VoxelType.UINT32),
            Map.entry("float", VoxelType.FLOAT32),
            Map.entry("double", VoxelType.FLOAT64));

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name =
                path.getFileName() == null ? "" : path.getFileName().toString().toLowerCase(Locale.ROOT);
        return new String(head, StandardCharsets.ISO_8859_1).startsWith("NRRD000")
                || name.endsWith(".nrrd")
                || name.endsWith(".nhdr");
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        Header header = readHeader(path);
        HeaderFields fields = header.fields();
        long[] sizes = sizes(fields);
        VoxelType type = voxelType(fields);
        double[] spacing = spacing(fields);
        VoxelGrid grid =
                VoxelGrid.checked(path, sizes[0], sizes[1], sizes[2], type, spacing[0], spacing[1], spacing[2]);
        List<DataPart> parts = parts(path, header, grid.byteCount());
        Volume volume = VoxelSource.of(path, grid, byteOrder(fields, type), parts, 1, 0, false)
                .read(options);
        Mat4 affine = affine(fields);
        return affine == null ? volume : volume.withAffine(affine);
    }

    /**
     * Where the voxels of a raw-encoded NRRD lie, for a memory-mapped read: one data file (the header's own for an
     * attached header), its byte skip applied.
     */
    static RawExtent rawExtent(Path path) throws VolumeException {
        Header header = readHeader(path);
        HeaderFields fields = header.fields();
        long[] sizes = sizes(fields);
        VoxelType type = voxelType(fields);
        if (compression(fields) != Compression.NONE) {
            throw fields.error("has encoding '" + fields.required("encoding")
                    + "'; a memory-mapped read needs raw encoding (unu save -e raw)");
        }
        if (header.dataFiles() != null && header.dataFiles().size() != 1) {
            throw fields.error("spreads its data over " + header.dataFiles().size()
                    + " files; a memory-mapped read needs one data file");
        }
        double bytes = (double) sizes[0] * sizes[1] * sizes[2] * type.bytes();
        DataPart part =
                parts(path, header, (long) Math.min(bytes, Long.MAX_VALUE)).get(0);
        return RawExtent.checked(
                part.file(), part.offset() + part.skip(), sizes, type, byteOrder(fields, type), spacing(fields));
    }

    /** The three sizes of a 3-dimensional NRRD. */
    private static long[] sizes(HeaderFields fields) throws VolumeException {
        if (fields.longs("dimension", 1)[0] != 3) {
            throw fields.error(
                    "has dimension " + fields.required("dimension") + "; only 3-dimensional scalar volumes are read");
        }
        return fields.longs("sizes", 3);
    }

    /**
     * The header's fields and where its data are.
     * @param dataFiles  what a {@code data file} field names, or null
     * @param dataOffset where attached data start, after the blank line that ends the header; -1 without one
     */
    private record Header(HeaderFields fields, List<Path> dataFiles, long dataOffset) {}

    private static Header readHeader(Path path) throws VolumeException {
        HeaderFields fields = new HeaderFields(path);
        List<Path> dataFiles = null;
        try (InputStream in = VolumeFiles.open(path)) {
            AsciiHeader header = new AsciiHeader(path, in);
            String magic = header.readLine();
            if (magic == null || !MAGIC.matcher(magic).matches()) {
                throw new VolumeException(path, "does not start with the NRRD magic (NRRD0001 to NRRD0005)");
            }
            for (String line; (line = header.readLine()) != null; ) {
                if (line.isEmpty()) return new Header(fields, dataFiles, header.bytesRead());
                int colon = line.indexOf(": "), keyValue = line.indexOf(":=");
                if (line.startsWith("#") || (keyValue >= 0 && (colon < 0 || keyValue < colon))) continue;
                if (colon < 0)
                    throw new VolumeException(path, "header line '" + line + "' is neither a field nor a comment");
                String field = line.substring(0, colon), value = line.substring(colon + 2);
                if (field.equals("data file") || field.equals("datafile"))
                    dataFiles = DataFiles.parse(path, value, header);
                else fields.put(field, value);
            }
            return new Header(fields, dataFiles, -1);
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
    }

    /** The data parts of {@code byteCount} voxel bytes: the named data files, or the data after the header. */
    private static List<DataPart> parts(Path path, Header header, long byteCount) throws VolumeException {
        if (header.dataFiles() != null) return parts(header.fields(), header.dataFiles(), 0, byteCount);
        if (header.dataOffset() >= 0) return parts(header.fields(), List.of(path), header.dataOffset(), byteCount);
        throw header.fields().error("has neither a 'data file' field nor data after a blank line");
    }

    private static List<DataPart> parts(HeaderFields fields, List<Path> files, long offset, long byteCount)
            throws VolumeException {
        Compression compression = compression(fields);
        long skip = fields.text("byte skip").isPresent() ? fields.longs("byte skip", 1)[0] : 0;
        if (fields.text("line skip").isPresent() && fields.longs("line skip", 1)[0] != 0) {
            throw fields.error("uses 'line skip', which is not supported");
        }
        if (skip < -1 || (skip == -1 && compression != Compression.NONE)) {
            throw fields.error("byte skip " + skip + " is invalid (-1, data at the end, needs raw encoding)");
        }
        List<DataPart> parts = new ArrayList<>(files.size());
        long share = byteCount / files.size();
        for (Path file : files) {
            parts.add(
                    skip == -1
                            ? new DataPart(file, Math.max(offset, VolumeFiles.size(file) - share), compression, 0)
                            : new DataPart(file, offset, compression, skip));
        }
        return parts;
    }

    private static VoxelType voxelType(HeaderFields fields) throws VolumeException {
        String name = fields.required("type");
        VoxelType type = TYPES.get(name.toLowerCase(Locale.ROOT));
        if (type == null) {
            throw fields.error("type '" + name + "' is not supported (int8, uint8, int16, uint16 or float)");
        }
        return type;
    }

    private static Compression compression(HeaderFields fields) throws VolumeException {
        String encoding = fields.required("encoding");
        switch (encoding.toLowerCase(Locale.ROOT)) {
            case "raw":
                return Compression.NONE;
            case "gzip":
            case "gz":
                return Compression.GZIP;
            default:
                throw fields.error("encoding '" + encoding + "' is not supported (raw or gzip)");
        }
    }

    private static ByteOrder byteOrder(HeaderFields fields, VoxelType type) throws VolumeException {
        if (type.bytes() == 1) return ByteOrder.LITTLE_ENDIAN;
        String endian = fields.required("endian");
        switch (endian.toLowerCase(Locale.ROOT)) {
            case "little":
                return ByteOrder.LITTLE_ENDIAN;
            case "big":
                return ByteOrder.BIG_ENDIAN;
            default:
                throw fields.error("endian '" + endian + "' is neither little nor big");
        }
    }

    /** The {@code count} parenthesized vectors of a field, such as {@code (1,0,0) (0,1,0) (0,0,1)}. */
    private static double[][] vectors(HeaderFields fields, String name, int count) throws VolumeException {
        String text = fields.required(name);
        Matcher vector = VECTOR.matcher(text);
        double[][] vectors = new double[count][];
        for (int n = 0; n < count; n++) {
            if (!vector.find())
                throw fields.error("'" + name + "' should hold " + count + " vector(s), got '" + text + "'");
            String[] components = vector.group(1).split(",");
            vectors[n] = new double[components.length];
            for (int c = 0; c < components.length; c++) vectors[n][c] = fields.number(name, components[c].trim());
        }
        return vectors;
    }

    /**
     * Index to RAS+ from {@code space directions} (one column per axis) and {@code space origin} (0 without one),
     * in a patient {@code space} (RAS, LAS or LPS, either spelling), turned to RAS; null without a patient space or
     * directions, or with a direction that is not three finite numbers (NaN marks a non-spatial axis).
     */
    private static Mat4 affine(HeaderFields fields) throws VolumeException {
        String space = fields.text("space").orElse("").toLowerCase(Locale.ROOT);
        double[] flip = SPACE_FLIPS.get(space);
        if (flip == null || fields.text("space directions").isEmpty()) return null;
        double[][] axes = vectors(fields, "space directions", 3);
        double[] origin =
                fields.text("space origin").isPresent() ? vectors(fields, "space origin", 1)[0] : new double[3];
        if (origin.length != 3) return null;
        double[] rows = new double[16];
        for (int d = 0; d < 3; d++) {
            for (int axis = 0; axis < 3; axis++) {
                if (axes[axis].length != 3) return null;
                rows[4 * d + axis] = flip[d] * axes[axis][d];
            }
            rows[4 * d + 3] = flip[d] * origin[d];
        }
        rows[15] = 1;
        for (double x : rows) if (!Double.isFinite(x)) return null;
        return Mat4.ofRows(rows);
    }

    /** From {@code spacings}, else from the lengths of {@code space directions}, else 1; NaN (unknown) is 1. */
    private static double[] spacing(HeaderFields fields) throws VolumeException {
        double[] spacing = {1, 1, 1};
        if (fields.text("spacings").isPresent()) {
            spacing = fields.doubles("spacings", 3);
        } else if (fields.text("space directions").isPresent()) {
            double[][] directions = vectors(fields, "space directions", 3);
            for (int axis = 0; axis < 3; axis++) {
                double squares = 0;
                for (double c : directions[axis]) squares += c * c;
                spacing[axis] = Math.sqrt(squares);
            }
        }
        for (int axis = 0; axis < 3; axis++) spacing[axis] = Double.isNaN(spacing[axis]) ? 1 : Math.abs(spacing[axis]);
        return spacing;
    }
}
