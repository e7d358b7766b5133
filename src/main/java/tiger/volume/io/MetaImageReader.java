package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import tiger.math.Mat4;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * MetaImage: {@code Key = Value} lines up to {@code ElementDataFile}, which is {@code LOCAL} (the data follows, as
 * in {@code .mha}), one file, a {@code pattern first last step} series or a {@code LIST}. Plain or zlib-compressed
 * ({@code CompressedData = True}) scalar data of three dimensions.
 */
final class MetaImageReader implements VolumeReader {
    private static final String DATA_FILE = "ElementDataFile";
    private static final Map<String, VoxelType> TYPES = Map.of(
            "MET_UCHAR",
            VoxelType.UINT8,
            "MET_CHAR",
            VoxelType.INT8,
            "MET_USHORT",
            VoxelType.UINT16,
            "MET_SHORT",
            VoxelType.INT16,
            "MET_INT",
            VoxelType.INT32,
            "MET_UINT",
            VoxelType.UINT32,
            "MET_FLOAT",
            VoxelType.FLOAT32,
            "MET_DOUBLE",
            VoxelType.FLOAT64);

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name =
                path.getFileName() == null ? "" : path.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".mhd") || name.endsWith(".mha");
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        Header header = readHeader(path);
        HeaderFields fields = header.fields();
        if (!fields.text("ObjectType").orElse("Image").equalsIgnoreCase("Image")) {
            throw fields.error("ObjectType is " + fields.required("ObjectType") + ", not Image");
        }
        if (fields.longs("NDims", 1)[0] != 3) {
            throw fields.error("NDims is " + fields.required("NDims") + "; only 3D volumes are read");
        }
        if (fields.text("ElementNumberOfChannels").isPresent() && fields.longs("ElementNumberOfChannels", 1)[0] != 1) {
            throw fields.error(
                    "has " + fields.required("ElementNumberOfChannels") + " channels; only scalar volumes are read");
        }
        long[] dims = fields.longs("DimSize", 3);
        double[] spacing = fields.text("ElementSpacing").isPresent()
                ? fields.doubles("ElementSpacing", 3)
                : fields.text("ElementSize").isPresent() ? fields.doubles("ElementSize", 3) : new double[] {1, 1, 1};
        VoxelGrid grid = VoxelGrid.checked(
                path,
                dims[0],
                dims[1],
                dims[2],
                voxelType(fields),
                Math.abs(spacing[0]),
                Math.abs(spacing[1]),
                Math.abs(spacing[2]));
        ByteOrder order = flag(fields, "ElementByteOrderMSB") || flag(fields, "BinaryDataByteOrderMSB")
                ? ByteOrder.BIG_ENDIAN
                : ByteOrder.LITTLE_ENDIAN;
        List<DataPart> parts =
                parts(fields, header.local() ? List.of(path) : header.dataFiles(), header.localOffset(), grid);
        Volume volume = VoxelSource.of(path, grid, order, parts, 1, 0, false).read(options);
        Mat4 affine = affine(fields, grid);
        return affine == null ? volume : volume.withAffine(affine);
    }

    /**
     * Index to RAS+, as ITK (which writes the format) reads the header: {@code TransformMatrix} (or
     * {@code Rotation}, {@code Orientation}), each three numbers one voxel axis' direction, times the spacing, and
     * {@code Offset} (or {@code Origin}, {@code Position}), in ITK's world, LPS, turned to RAS by negating x and y.
     * Without a matrix the axes are ITK's default, x, y and z; null when the header has neither, or a value that is
     * not finite. {@code AnatomicalOrientation} is not read: ITK reads the directions from the matrix alone.
     */
    private static Mat4 affine(HeaderFields fields, VoxelGrid grid) throws VolumeException {
        String matrix = first(fields, "TransformMatrix", "Rotation", "Orientation");
        String offset = first(fields, "Offset", "Origin", "Position");
        if (matrix == null && offset == null) return null;
        double[] axes = matrix == null ? new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1} : fields.doubles(matrix, 9);
        double[] origin = offset == null ? new double[3] : fields.doubles(offset, 3);
        double[] spacing = {grid.sx(), grid.sy(), grid.sz()};
        double[] rows = new double[16];
        for (int d = 0; d < 3; d++) {
            double flip = d < 2 ? -1 : 1;
            for (int axis = 0; axis < 3; axis++) rows[4 * d + axis] = flip * axes[3 * axis + d] * spacing[axis];
            rows[4 * d + 3] = flip * origin[d];
        }
        rows[15] = 1;
        for (double x : rows) if (!Double.isFinite(x)) return null;
        return Mat4.ofRows(rows);
    }

    /** The first of {@code names} the header has, or null. */
    private static String first(HeaderFields fields, String... names) {
        for (String name : names) if (fields.text(name).isPresent()) return name;
        return null;
    }

    /**
     * The header's fields and where its data are.
     * @param dataFiles   the separate data files, or null when the data follow the header
     * @param localOffset where the data start in the header's own file ({@code ElementDataFile = LOCAL}); else -1
     */
    private record Header(HeaderFields fields, List<Path> dataFiles, long localOffset) {
        boolean local() {
            return localOffset >= 0;
        }
    }

    /** The fields up to {@code ElementDataFile}, which the format puts last. */
    private static Header readHeader(Path path) throws VolumeException {
        HeaderFields fields = new HeaderFields(path);
        try (InputStream in = VolumeFiles.open(path)) {
            AsciiHeader header = new AsciiHeader(path, in);
            for (String line; (line = header.readLine()) != null; ) {
                if (line.isBlank()) continue;
                int equals = line.indexOf('=');
                if (equals < 0) throw new VolumeException(path, "header line '" + line + "' is not 'Key = Value'");
                String key = line.substring(0, equals).trim(),
                        value = line.substring(equals + 1).trim();
                if (!key.equalsIgnoreCase(DATA_FILE)) {
                    fields.put(key, value);
                } else if (value.equalsIgnoreCase("LOCAL")) {
                    return new Header(fields, null, header.bytesRead());
                } else {
                    return new Header(fields, DataFiles.parse(path, value, header), -1);
                }
            }
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        throw fields.error("has no '" + DATA_FILE + "' field");
    }

    /** @param localOffset where the data starts in the header's own file, or -1 for separate data files */
    private static List<DataPart> parts(HeaderFields fields, List<Path> files, long localOffset, VoxelGrid grid)
            throws VolumeException {
        Compression compression = flag(fields, "CompressedData") ? Compression.ZLIB : Compression.NONE;
        long headerSize = fields.text("HeaderSize").isPresent() ? fields.longs("HeaderSize", 1)[0] : 0;
        if (headerSize < -1 || (headerSize == -1 && compression != Compression.NONE)) {
            throw fields.error(
                    "HeaderSize " + headerSize + " is invalid (-1, data at the end, needs uncompressed data)");
        }
        List<DataPart> parts = new ArrayList<>(files.size());
        long share = grid.byteCount() / files.size();
        for (Path file : files) {
            long offset = localOffset >= 0
                    ? localOffset
                    : headerSize == -1 ? Math.max(0, VolumeFiles.size(file) - share) : headerSize;
            parts.add(new DataPart(file, offset, compression, 0));
        }
        return parts;
    }

    private static VoxelType voxelType(HeaderFields fields) throws VolumeException {
        String name = fields.required("ElementType");
        VoxelType type = TYPES.get(name.toUpperCase(Locale.ROOT));
        if (type == null) {
            throw fields.error("ElementType " + name
                    + " is not supported (MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT or MET_FLOAT)");
        }
        return type;
    }

    private static boolean flag(HeaderFields fields, String key) throws VolumeException {
        String value = fields.text(key).orElse("False");
        if (value.equalsIgnoreCase("True")) return true;
        if (value.equalsIgnoreCase("False")) return false;
        throw fields.error(key + " is '" + value + "', neither True nor False");
    }
}
