package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.stream.Collectors;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * VTK XML image data ({@code .vti}) of one piece: the point data's active scalars (or its first array), inline
 * base64 or appended (raw or base64), uncompressed or zlib-compressed, either byte order. Origin and direction are
 * not applied.
 */
final class VtiReader implements VolumeReader {
    private static final Map<String, VoxelType> TYPES = Map.of(
            "Int8",
            VoxelType.INT8,
            "UInt8",
            VoxelType.UINT8,
            "Int16",
            VoxelType.INT16,
            "UInt16",
            VoxelType.UINT16,
            "Int32",
            VoxelType.INT32,
            "UInt32",
            VoxelType.UINT32,
            "Float32",
            VoxelType.FLOAT32,
            "Float64",
            VoxelType.FLOAT64);
    private static final String ZLIB = "vtkZLibDataCompressor";

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name =
                path.getFileName() == null ? "" : path.getFileName().toString().toLowerCase(Locale.ROOT);
        return Files.isRegularFile(path)
                && (name.endsWith(".vti") || new String(head, StandardCharsets.ISO_8859_1).contains("<VTKFile"));
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        XmlElements xml = XmlElements.scan(path);
        HeaderFields file = attributes(path, only(path, xml, "VTKFile", null));
        if (!file.text("type").orElse("").equals("ImageData")) {
            throw file.error("is a VTK XML " + file.text("type").orElse("file without a type") + ", not ImageData");
        }
        XmlElements.Element array = scalars(path, xml);
        HeaderFields data = attributes(path, array);
        VoxelGrid grid = grid(path, xml, data);
        String format = data.text("format").orElse("ascii");
        long start;
        boolean base64;
        if (format.equals("binary")) {
            start = array.contentOffset();
            base64 = true;
        } else if (format.equals("appended") && xml.appendedOffset() >= 0) {
            long offset = data.longs("offset", 1)[0];
            if (offset < 0) throw data.error("array offset " + offset + " is negative");
            start = xml.appendedOffset() + offset;
            base64 = !attributes(path, only(path, xml, "AppendedData", "VTKFile"))
                    .text("encoding")
                    .orElse("base64")
                    .equals("raw");
        } else {
            throw data.error("array format '" + format + "' is not supported (binary, or appended with AppendedData)");
        }
        VtkArrayData encoding = new VtkArrayData(path, base64, compressed(file), wordBytes(file), byteOrder(file));
        try (InputStream in = VolumeFiles.open(path)) {
            in.skipNBytes(start);
            return encoding.read(in, VolumeFiles.size(path) - start, grid, options)
                    .build(1, 0);
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
    }

    /** The whole extent and spacing of the image, and the array's type; one piece must cover the extent. */
    private static VoxelGrid grid(Path path, XmlElements xml, HeaderFields array) throws VolumeException {
        HeaderFields image = attributes(path, only(path, xml, "ImageData", "VTKFile"));
        HeaderFields piece = attributes(path, only(path, xml, "Piece", "ImageData"));
        long[] extent = image.longs("WholeExtent", 6);
        if (!piece.required("Extent")
                .trim()
                .equals(image.required("WholeExtent").trim())) {
            throw piece.error("piece extent " + piece.required("Extent")
                    + " does not cover the whole extent; only single-piece images are read");
        }
        double[] spacing = image.text("Spacing").isPresent() ? image.doubles("Spacing", 3) : new double[] {1, 1, 1};
        String typeName = array.required("type");
        VoxelType type = TYPES.get(typeName);
        if (type == null) {
            throw array.error("array type " + typeName + " is not supported (Int8, UInt8, Int16, UInt16 or Float32)");
        }
        if (!array.text("NumberOfComponents").orElse("1").trim().equals("1")) {
            throw array.error(
                    "array has " + array.required("NumberOfComponents") + " components; only scalars are read");
        }
        return VoxelGrid.checked(
                path,
                VoxelGrid.extentPoints(extent[0], extent[1]),
                VoxelGrid.extentPoints(extent[2], extent[3]),
                VoxelGrid.extentPoints(extent[4], extent[5]),
                type,
                Math.abs(spacing[0]),
                Math.abs(spacing[1]),
                Math.abs(spacing[2]));
    }

    /** The point data array named by PointData's Scalars attribute, or else its first array. */
    private static XmlElements.Element scalars(Path path, XmlElements xml) throws VolumeException {
        Optional<String> active = Optional.ofNullable(
                only(path, xml, "PointData", "Piece").attributes().get("Scalars"));
        List<XmlElements.Element> arrays = xml.elements().stream()
                .filter(e -> e.name().equals("DataArray") && "PointData".equals(e.parent()))
                .collect(Collectors.toList());
        return arrays.stream()
                .filter(a -> active.isEmpty() || active.get().equals(a.attribute("Name", "")))
                .findFirst()
                .orElseThrow(() -> new VolumeException(
                        path,
                        active.map(name -> "has no point data array named " + name)
                                .orElse("has no point data array")));
    }

    /** The one element named {@code name} inside {@code parent} (null: at the top). */
    private static XmlElements.Element only(Path path, XmlElements xml, String name, String parent)
            throws VolumeException {
        List<XmlElements.Element> found = xml.elements().stream()
                .filter(e -> e.name().equals(name) && Objects.equals(e.parent(), parent))
                .collect(Collectors.toList());
        if (found.size() != 1) {
            throw new VolumeException(
                    path,
                    "has " + found.size() + " <" + name + "> elements"
                            + (parent == null ? "" : " in <" + parent + ">")
                            + " where one is needed");
        }
        return found.get(0);
    }

    private static HeaderFields attributes(Path path, XmlElements.Element element) {
        HeaderFields fields = new HeaderFields(path);
        element.attributes().forEach(fields::put);
        return fields;
    }

    private static boolean compressed(HeaderFields file) throws VolumeException {
        String compressor = file.text("compressor").orElse("");
        if (compressor.isEmpty()) return false;
        if (compressor.equals(ZLIB)) return true;
        throw file.error("compressor " + compressor + " is not supported (only " + ZLIB + ")");
    }

    private static int wordBytes(HeaderFields file) throws VolumeException {
        String header = file.text("header_type").orElse("UInt32");
        if (header.equals("UInt32")) return 4;
        if (header.equals("UInt64")) return 8;
        throw file.error("header_type " + header + " is neither UInt32 nor UInt64");
    }

    private static ByteOrder byteOrder(HeaderFields file) throws VolumeException {
        String order = file.text("byte_order").orElse("LittleEndian");
        if (order.equals("LittleEndian")) return ByteOrder.LITTLE_ENDIAN;
        if (order.equals("BigEndian")) return ByteOrder.BIG_ENDIAN;
        throw file.error("byte_order " + order + " is neither LittleEndian nor BigEndian");
    }
}
