package tiger.volume.io;

import static tiger.volume.TestVolumes.storedBytes;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Base64;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;
import java.util.zip.GZIPOutputStream;
import javax.imageio.ImageIO;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * Test-only writers: each puts a volume into one format as its own specification lays it out, for round trips
 * through the readers. DICOM has a writer of its own ({@link DicomWriter}).
 */
final class FormatWriters {
    /** Where a detached NRRD header puts its data. */
    enum NrrdData {
        ATTACHED,
        ONE_FILE,
        PATTERN,
        LIST
    }

    /** How a .vti file stores its array. */
    enum VtiData {
        INLINE_BASE64,
        APPENDED_RAW,
        APPENDED_BASE64
    }

    /** Bytes per zlib block in .vti files: small, so that test volumes span several blocks and a partial last one. */
    private static final int VTI_BLOCK = 4096;

    private FormatWriters() {}

    static void raw(Volume v, Path file, ByteOrder order, boolean gzip) throws IOException {
        write(file, storedBytes(v, order), gzip);
    }

    /** One file per slice, named by {@code pattern} from index {@code first} on. */
    static List<Path> rawSlices(Volume v, Path folder, String pattern, int first, ByteOrder order, boolean gzip)
            throws IOException {
        byte[] all = storedBytes(v, order);
        int slice = v.nx() * v.ny() * v.type().bytes();
        List<Path> files = new ArrayList<>();
        for (int k = 0; k < v.nz(); k++) {
            Path file = folder.resolve(String.format(Locale.ROOT, pattern, first + k));
            write(file, Arrays.copyOfRange(all, k * slice, (k + 1) * slice), gzip);
            files.add(file);
        }
        return files;
    }

    /** One greyscale image per slice ({@code format} "png" or "tiff"), 8-bit for uint8, 16-bit for uint16. */
    static void imageSlices(Volume v, Path folder, String pattern, int first, String format) throws IOException {
        boolean wide = v.type() == VoxelType.UINT16;
        for (int k = 0; k < v.nz(); k++) {
            BufferedImage image = new BufferedImage(
                    v.nx(), v.ny(), wide ? BufferedImage.TYPE_USHORT_GRAY : BufferedImage.TYPE_BYTE_GRAY);
            for (int j = 0; j < v.ny(); j++) {
                for (int i = 0; i < v.nx(); i++) image.getRaster().setSample(i, j, 0, (int) v.stored(v.index(i, j, k)));
            }
            if (!ImageIO.write(
                    image,
                    format,
                    folder.resolve(String.format(Locale.ROOT, pattern, first + k))
                            .toFile())) {
                throw new IOException("no ImageIO writer for " + format);
            }
        }
    }

    static void volvisDat(Volume v, Path file) throws IOException {
        ByteBuffer dims = ByteBuffer.allocate(6)
                .order(ByteOrder.LITTLE_ENDIAN)
                .putShort((short) v.nx())
                .putShort((short) v.ny())
                .putShort((short) v.nz());
        write(file, concat(dims.array(), storedBytes(v, ByteOrder.LITTLE_ENDIAN)), false);
    }

    /** NRRD with {@code header} as the .nrrd or .nhdr file; detached data go beside it as {@code <name>.raw[.gz]}. */
    static void nrrd(Volume v, Path header, ByteOrder order, boolean gzip, NrrdData data) throws IOException {
        String type = Map.of(
                        VoxelType.INT8,
                        "signed char",
                        VoxelType.UINT8,
                        "uchar",
                        VoxelType.INT16,
                        "short",
                        VoxelType.UINT16,
                        "unsigned short",
                        VoxelType.INT32,
                        "int",
                        VoxelType.UINT32,
                        "uint",
                        VoxelType.FLOAT32,
                        "float",
                        VoxelType.FLOAT64,
                        "double")
                .get(v.type());
        StringBuilder text = new StringBuilder("NRRD0004\n# written by a test\n")
                .append("type: ")
                .append(type)
                .append('\n')
                .append("dimension: 3\n")
                .append("sizes: ")
                .append(v.nx())
                .append(' ')
                .append(v.ny())
                .append(' ')
                .append(v.nz())
                .append('\n')
                .append("space directions: (")
                .append(v.sx())
                .append(",0,0) (0,")
                .append(v.sy())
                .append(",0) (0,0,")
                .append(v.sz())
                .append(")\n")
                .append("endian: ")
                .append(order == ByteOrder.BIG_ENDIAN ? "big" : "little")
                .append('\n')
                .append("encoding: ")
                .append(gzip ? "gzip" : "raw")
                .append('\n')
                .append("note:=a key/value pair: ignored\n");
        String name = header.getFileName().toString();
        switch (data) {
            case ATTACHED:
                ByteArrayOutputStream out = new ByteArrayOutputStream();
                out.write(text.append('\n').toString().getBytes(StandardCharsets.US_ASCII));
                out.write(encode(storedBytes(v, order), gzip));
                Files.write(header, out.toByteArray());
                return;
            case ONE_FILE:
                raw(v, header.resolveSibling(name + ".raw"), order, gzip);
                text.append("data file: ").append(name).append(".raw\n");
                break;
            case PATTERN:
                rawSlices(v, header.getParent(), name + ".%03d", 1, order, gzip);
                text.append("data file: ")
                        .append(name)
                        .append(".%03d 1 ")
                        .append(v.nz())
                        .append(" 1 2\n");
                break;
            case LIST:
                text.append("data file: LIST\n");
                for (Path slice : rawSlices(v, header.getParent(), name + "-%d.slice", 0, order, gzip)) {
                    text.append(slice.getFileName()).append('\n');
                }
                break;
            default:
                throw new AssertionError(data);
        }
        Files.writeString(header, text, StandardCharsets.US_ASCII);
    }

    /** MetaImage: a .mha with its data after the header, or a .mhd with the data in {@code <name>.raw}. */
    static void metaImage(Volume v, Path header, ByteOrder order, boolean compressed, boolean local)
            throws IOException {
        String type = Map.of(
                        VoxelType.INT8,
                        "MET_CHAR",
                        VoxelType.UINT8,
                        "MET_UCHAR",
                        VoxelType.INT16,
                        "MET_SHORT",
                        VoxelType.UINT16,
                        "MET_USHORT",
                        VoxelType.INT32,
                        "MET_INT",
                        VoxelType.UINT32,
                        "MET_UINT",
                        VoxelType.FLOAT32,
                        "MET_FLOAT",
                        VoxelType.FLOAT64,
                        "MET_DOUBLE")
                .get(v.type());
        byte[] data = storedBytes(v, order);
        byte[] packed = compressed ? zlib(data) : data;
        String dataFile = local ? "LOCAL" : header.getFileName() + ".raw";
        String text = "ObjectType = Image\nNDims = 3\nBinaryData = True\n"
                + "BinaryDataByteOrderMSB = " + (order == ByteOrder.BIG_ENDIAN ? "True" : "False") + "\n"
                + "CompressedData = " + (compressed ? "True\nCompressedDataSize = " + packed.length : "False") + "\n"
                + "DimSize = " + v.nx() + " " + v.ny() + " " + v.nz() + "\n"
                + "ElementSpacing = " + v.sx() + " " + v.sy() + " " + v.sz() + "\n"
                + "ElementType = " + type + "\n"
                + "ElementDataFile = " + dataFile + "\n";
        byte[] head = text.getBytes(StandardCharsets.US_ASCII);
        if (local) {
            Files.write(header, concat(head, packed));
        } else {
            Files.write(header, head);
            Files.write(header.resolveSibling(dataFile), packed);
        }
    }

    /** NIfTI-1 single file (n+1) with the volume's rescale as scl_slope and scl_inter, and its affine as the sform. */
    static void nifti(Volume v, Path file, ByteOrder order, boolean gzip) throws IOException {
        write(file, concat(niftiHeader(v, order, "n+1", 352), storedBytes(v, order)), gzip);
    }

    /** A NIfTI-1 pair (ni1): the header in {@code x.hdr}, the voxels in {@code x.img} beside it. */
    static void niftiPair(Volume v, Path header, ByteOrder order) throws IOException {
        Files.write(header, niftiHeader(v, order, "ni1", 0));
        String name = header.getFileName().toString();
        write(header.resolveSibling(name.substring(0, name.length() - 4) + ".img"), storedBytes(v, order), false);
    }

    /** The 348-byte header and, for a single file, the 4 bytes of its empty extension. */
    private static byte[] niftiHeader(Volume v, ByteOrder order, String magic, int voxOffset) {
        ByteBuffer h = ByteBuffer.allocate(voxOffset == 0 ? 348 : voxOffset).order(order);
        h.putInt(0, 348);
        short[] dims = {3, (short) v.nx(), (short) v.ny(), (short) v.nz(), 1, 1, 1, 1};
        for (int d = 0; d < 8; d++) h.putShort(40 + 2 * d, dims[d]);
        int datatype = Map.of(
                        VoxelType.UINT8,
                        2,
                        VoxelType.INT16,
                        4,
                        VoxelType.FLOAT32,
                        16,
                        VoxelType.INT8,
                        256,
                        VoxelType.UINT16,
                        512,
                        VoxelType.INT32,
                        8,
                        VoxelType.UINT32,
                        768,
                        VoxelType.FLOAT64,
                        64)
                .get(v.type());
        h.putShort(70, (short) datatype).putShort(72, (short) (8 * v.type().bytes()));
        float[] pixdim = {1, (float) v.sx(), (float) v.sy(), (float) v.sz()};
        for (int d = 0; d < 4; d++) h.putFloat(76 + 4 * d, pixdim[d]);
        h.putFloat(108, voxOffset).putFloat(112, (float) v.slope()).putFloat(116, (float) v.intercept());
        v.affine()
                .ifPresent(
                        m -> { // as the sform (code 2, aligned to another file), rows in float
                            h.putShort(254, (short) 2);
                            for (int n = 0; n < 12; n++) h.putFloat(280 + 4 * n, (float) m.get(n / 4, n % 4));
                        });
        h.position(344);
        h.put(magic.getBytes(StandardCharsets.US_ASCII)).put((byte) 0);
        return h.array();
    }

    /** Legacy VTK structured points, binary big-endian; {@code vectorsFirst} puts a vector array before the scalars. */
    static void legacyVtk(Volume v, Path file, boolean vectorsFirst) throws IOException {
        legacyVtk(v, file, vectorsFirst, false);
    }

    /**
     * As above; {@code cellDataFirst} puts cell data before the point data: scalars of another type, a field of
     * two arrays and vectors, one value per cell.
     */
    static void legacyVtk(Volume v, Path file, boolean vectorsFirst, boolean cellDataFirst) throws IOException {
        String type = Map.of(
                        VoxelType.INT8,
                        "char",
                        VoxelType.UINT8,
                        "unsigned_char",
                        VoxelType.INT16,
                        "short",
                        VoxelType.UINT16,
                        "unsigned_short",
                        VoxelType.INT32,
                        "int",
                        VoxelType.UINT32,
                        "unsigned_int",
                        VoxelType.FLOAT32,
                        "float",
                        VoxelType.FLOAT64,
                        "double")
                .get(v.type());
        long points = v.voxelCount();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(("# vtk DataFile Version 3.0\nwritten by a test\nBINARY\n\nDATASET STRUCTURED_POINTS\n"
                        + "DIMENSIONS " + v.nx() + " " + v.ny() + " " + v.nz() + "\nSPACING " + v.sx() + " " + v.sy()
                        + " " + v.sz()
                        + "\nORIGIN 0 0 0\n")
                .getBytes(StandardCharsets.US_ASCII));
        if (cellDataFirst) {
            int cells = Math.max(1, v.nx() - 1) * Math.max(1, v.ny() - 1) * Math.max(1, v.nz() - 1);
            out.write(("CELL_DATA " + cells + "\nSCALARS id double 1\nLOOKUP_TABLE default\n")
                    .getBytes(StandardCharsets.US_ASCII));
            out.write(new byte[cells * 8]);
            out.write(
                    ("\nFIELD FieldData 2\nflags 2 " + cells + " unsigned_char\n").getBytes(StandardCharsets.US_ASCII));
            out.write(new byte[cells * 2]);
            out.write(("\nweights 1 " + cells + " float\n").getBytes(StandardCharsets.US_ASCII));
            out.write(new byte[cells * 4]);
            out.write("\nVECTORS flux float\n".getBytes(StandardCharsets.US_ASCII));
            out.write(new byte[cells * 12]);
            out.write('\n');
        }
        out.write(("POINT_DATA " + points + "\n").getBytes(StandardCharsets.US_ASCII));
        if (vectorsFirst) {
            out.write("VECTORS flow float\n".getBytes(StandardCharsets.US_ASCII));
            out.write(new byte[(int) points * 3 * 4]);
            out.write('\n');
        }
        out.write(("SCALARS density " + type + " 1\nLOOKUP_TABLE default\n").getBytes(StandardCharsets.US_ASCII));
        out.write(storedBytes(v, ByteOrder.BIG_ENDIAN));
        Files.write(file, out.toByteArray());
    }

    /** VTK XML image data in one piece; zlib data in blocks of {@value #VTI_BLOCK} bytes. */
    static void vti(Volume v, Path file, ByteOrder order, VtiData data, boolean zlib, boolean wideHeader)
            throws IOException {
        String type = Map.of(
                        VoxelType.INT8,
                        "Int8",
                        VoxelType.UINT8,
                        "UInt8",
                        VoxelType.INT16,
                        "Int16",
                        VoxelType.UINT16,
                        "UInt16",
                        VoxelType.INT32,
                        "Int32",
                        VoxelType.UINT32,
                        "UInt32",
                        VoxelType.FLOAT32,
                        "Float32",
                        VoxelType.FLOAT64,
                        "Float64")
                .get(v.type());
        byte[][] parts = vtiArray(storedBytes(v, order), order, zlib, wideHeader);
        boolean base64 = data != VtiData.APPENDED_RAW;
        String extent = "0 " + (v.nx() - 1) + " 0 " + (v.ny() - 1) + " 0 " + (v.nz() - 1);
        StringBuilder xml = new StringBuilder("<?xml version=\"1.0\"?>\n<!-- written by a test -->\n")
                .append("<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"")
                .append(order == ByteOrder.BIG_ENDIAN ? "BigEndian" : "LittleEndian")
                .append("\" header_type=\"")
                .append(wideHeader ? "UInt64" : "UInt32")
                .append('"')
                .append(zlib ? " compressor=\"vtkZLibDataCompressor\"" : "")
                .append(">\n")
                .append("  <ImageData WholeExtent=\"")
                .append(extent)
                .append("\" Origin=\"0 0 0\" Spacing=\"")
                .append(v.sx())
                .append(' ')
                .append(v.sy())
                .append(' ')
                .append(v.sz())
                .append("\">\n")
                .append("  <Piece Extent=\"")
                .append(extent)
                .append("\">\n")
                .append("    <PointData Scalars=\"density\">\n")
                .append("      <DataArray type=\"Float32\" Name=\"decoy\" format=\"ascii\"/>\n")
                .append("      <DataArray type=\"")
                .append(type)
                .append("\" Name=\"density\" format=\"")
                .append(data == VtiData.INLINE_BASE64 ? "binary\">\n        " : "appended\" offset=\"0\"/>\n");
        if (data == VtiData.INLINE_BASE64) {
            xml.append(Base64.getEncoder().encodeToString(parts[0]))
                    .append(Base64.getEncoder().encodeToString(parts[1]))
                    .append("\n      </DataArray>\n");
        }
        xml.append("    </PointData>\n    <CellData/>\n  </Piece>\n  </ImageData>\n");
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        if (data != VtiData.INLINE_BASE64) {
            xml.append("  <AppendedData encoding=\"")
                    .append(base64 ? "base64" : "raw")
                    .append("\">\n   _");
            out.write(xml.toString().getBytes(StandardCharsets.US_ASCII));
            for (byte[] part : parts) out.write(base64 ? Base64.getEncoder().encode(part) : part);
            out.write("\n  </AppendedData>\n".getBytes(StandardCharsets.US_ASCII));
        } else {
            out.write(xml.toString().getBytes(StandardCharsets.US_ASCII));
        }
        out.write("</VTKFile>\n".getBytes(StandardCharsets.US_ASCII));
        Files.write(file, out.toByteArray());
    }

    /** A .vti array's header and data: the byte count, or the block table and the zlib blocks. */
    private static byte[][] vtiArray(byte[] bytes, ByteOrder order, boolean zlib, boolean wideHeader) {
        int word = wideHeader ? 8 : 4;
        if (!zlib) return new byte[][] {words(order, word, bytes.length), bytes};
        int blocks = (bytes.length + VTI_BLOCK - 1) / VTI_BLOCK;
        long[] table = new long[3 + blocks];
        table[0] = blocks;
        table[1] = VTI_BLOCK;
        table[2] = bytes.length % VTI_BLOCK;
        ByteArrayOutputStream packed = new ByteArrayOutputStream();
        for (int b = 0; b < blocks; b++) {
            byte[] block = zlib(Arrays.copyOfRange(bytes, b * VTI_BLOCK, Math.min(bytes.length, (b + 1) * VTI_BLOCK)));
            table[3 + b] = block.length;
            packed.writeBytes(block);
        }
        return new byte[][] {words(order, word, table), packed.toByteArray()};
    }

    /** SLC with a 2x2 icon, every slice run-length encoded. */
    static void slc(Volume v, Path file) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(("11111\n" + v.nx() + " " + v.ny() + " " + v.nz() + " 8\n" + v.sx() + " " + v.sy() + " " + v.sz()
                        + "\n1 6 0 1\n2 2 X")
                .getBytes(StandardCharsets.US_ASCII));
        out.write(new byte[3 * 2 * 2]);
        byte[] all = storedBytes(v, ByteOrder.LITTLE_ENDIAN);
        int slice = v.nx() * v.ny();
        for (int k = 0; k < v.nz(); k++) {
            byte[] runs = runLength(Arrays.copyOfRange(all, k * slice, (k + 1) * slice));
            out.write((runs.length + " X").getBytes(StandardCharsets.US_ASCII));
            out.write(runs);
        }
        Files.write(file, out.toByteArray());
    }

    /** SLC runs: repeats of 3 or more as (count, value), the rest as literal runs (0x80 | count, bytes); 0 ends. */
    private static byte[] runLength(byte[] voxels) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int at = 0;
        while (at < voxels.length) {
            int repeat = 1;
            while (at + repeat < voxels.length && repeat < 127 && voxels[at + repeat] == voxels[at]) repeat++;
            if (repeat >= 3) {
                out.write(repeat);
                out.write(voxels[at]);
                at += repeat;
                continue;
            }
            int literal = 1;
            while (at + literal < voxels.length && literal < 127 && repeats(voxels, at + literal) < 3) literal++;
            out.write(0x80 | literal);
            out.write(voxels, at, literal);
            at += literal;
        }
        out.write(0);
        return out.toByteArray();
    }

    /** How many equal bytes start at {@code at}, counting up to 3. */
    private static int repeats(byte[] voxels, int at) {
        int n = 1;
        while (n < 3 && at + n < voxels.length && voxels[at + n] == voxels[at]) n++;
        return n;
    }

    /** A vtk.js image folder: index.json and the gzip-compressed array in data/. */
    static void vtkJs(Volume v, Path folder) throws IOException {
        String type = Map.of(
                        VoxelType.INT8,
                        "Int8Array",
                        VoxelType.UINT8,
                        "Uint8Array",
                        VoxelType.INT16,
                        "Int16Array",
                        VoxelType.UINT16,
                        "Uint16Array",
                        VoxelType.INT32,
                        "Int32Array",
                        VoxelType.UINT32,
                        "Uint32Array",
                        VoxelType.FLOAT32,
                        "Float32Array",
                        VoxelType.FLOAT64,
                        "Float64Array")
                .get(v.type());
        Files.createDirectories(folder.resolve("data"));
        write(folder.resolve("data/abc123.gz"), storedBytes(v, ByteOrder.LITTLE_ENDIAN), true);
        Files.writeString(
                folder.resolve("index.json"),
                "{\"vtkClass\": \"vtkImageData\", \"origin\": [0, 0, 0],"
                        + " \"spacing\": [" + v.sx() + ", " + v.sy() + ", " + v.sz() + "],"
                        + " \"extent\": [0, " + (v.nx() - 1) + ", 0, " + (v.ny() - 1) + ", 0, " + (v.nz() - 1) + "],"
                        + " \"pointData\": {\"vtkClass\": \"vtkDataSetAttributes\", \"arrays\": [{\"data\": {"
                        + " \"numberOfComponents\": 1, \"name\": \"ImageScalars\", \"vtkClass\": \"vtkDataArray\","
                        + " \"dataType\": \"" + type + "\", \"size\": " + v.voxelCount() + ","
                        + " \"ref\": {\"registration\": \"setScalars\", \"encode\": \"LittleEndian\", \"basepath\": \"data\","
                        + " \"id\": \"abc123\"}}}]}}");
    }

    static byte[] gzip(byte[] bytes) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (OutputStream gz = new GZIPOutputStream(out)) {
            gz.write(bytes);
        } catch (IOException e) {
            throw new AssertionError(e);
        }
        return out.toByteArray();
    }

    static byte[] zlib(byte[] bytes) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (OutputStream z = new DeflaterOutputStream(out, new Deflater(Deflater.BEST_SPEED))) {
            z.write(bytes);
        } catch (IOException e) {
            throw new AssertionError(e);
        }
        return out.toByteArray();
    }

    static byte[] concat(byte[] a, byte[] b) {
        byte[] both = Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, both, a.length, b.length);
        return both;
    }

    private static byte[] encode(byte[] bytes, boolean gzip) {
        return gzip ? gzip(bytes) : bytes;
    }

    private static void write(Path file, byte[] bytes, boolean gzip) throws IOException {
        Files.write(file, encode(bytes, gzip));
    }

    private static byte[] words(ByteOrder order, int word, long... values) {
        ByteBuffer b = ByteBuffer.allocate(values.length * word).order(order);
        for (long value : values) {
            if (word == 8) b.putLong(value);
            else b.putInt((int) value);
        }
        return b.array();
    }
}
