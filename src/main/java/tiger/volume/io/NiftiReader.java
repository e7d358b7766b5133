package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * NIfTI-1, single file ({@code .nii}, magic {@code n+1}) or header/image pair ({@code .hdr} + {@code .img}, magic
 * {@code ni1}), either one gzip-compressed; little- or big-endian as {@code sizeof_hdr} tells. Physical values are
 * {@code scl_slope·stored + scl_inter}, with slope 0 meaning no scaling as the standard says. Spacing is
 * {@code |pixdim[1..3]|}; a zero or non-finite one (which some writers leave) is read as 1 and a non-finite
 * {@code scl_slope} as no scaling, each with a warning on the volume. qform and sform are not applied.
 */
final class NiftiReader implements VolumeReader {
    private static final int HEADER_BYTES = 348;
    private static final int MIN_SINGLE_FILE_OFFSET = 352;

    /** What the magic at byte 344 says: one file holding header and voxels, or a header with its image beside it. */
    private enum Magic {
        SINGLE_FILE("n+1\0"), PAIR("ni1\0"), NONE("");

        final String text;

        Magic(String text) { this.text = text; }

        static Magic of(byte[] header) {
            String magic = new String(header, 344, 4, StandardCharsets.ISO_8859_1);
            for (Magic m : values()) {
                if (magic.equals(m.text)) return m;
            }
            return NONE;
        }
    }

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name = path.getFileName() == null ? "" : path.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".nii") || name.endsWith(".nii.gz") || (head.length >= HEADER_BYTES && Magic.of(head) != Magic.NONE);
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        byte[] bytes;
        try (InputStream in = VolumeFiles.compressionOf(path).decode(VolumeFiles.open(path))) {
            bytes = in.readNBytes(HEADER_BYTES);
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        if (bytes.length < HEADER_BYTES) throw new VolumeException(path, "is shorter than the 348-byte NIfTI-1 header");
        ByteBuffer header = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
        if (header.getInt(0) != HEADER_BYTES) header.order(ByteOrder.BIG_ENDIAN);
        if (header.getInt(0) != HEADER_BYTES) {
            throw new VolumeException(path, "sizeof_hdr is " + header.order(ByteOrder.LITTLE_ENDIAN).getInt(0)
                    + ", not 348: not a NIfTI-1 file");
        }
        Magic magic = Magic.of(bytes);
        if (magic == Magic.NONE) {
            throw new VolumeException(path, "magic is '" + new String(bytes, 344, 3, StandardCharsets.ISO_8859_1).trim()
                    + "', neither n+1 nor ni1: not a NIfTI-1 file");
        }
        List<String> warnings = new ArrayList<>();
        VoxelGrid grid = grid(path, header, warnings);
        double offset = header.getFloat(108);
        double lowest = magic == Magic.PAIR ? 0 : MIN_SINGLE_FILE_OFFSET;
        if (!(offset >= lowest) || offset != Math.rint(offset) || offset > Integer.MAX_VALUE) {
            throw new VolumeException(path, "vox_offset " + offset + " is not a valid whole byte offset");
        }
        double slope = header.getFloat(112), intercept = header.getFloat(116);
        boolean scaled = slope != 0 && Double.isFinite(slope);
        if (!Double.isFinite(slope)) warnings.add("scl_slope is " + slope + ": the data are read unscaled");
        if (scaled && !Double.isFinite(intercept)) warnings.add("scl_inter is " + intercept + ": read as 0");
        Path data = magic == Magic.PAIR ? imageFile(path) : path;
        DataPart part = new DataPart(data, 0, VolumeFiles.compressionOf(data), (long) offset);
        return VoxelSource.of(path, grid, header.order(), List.of(part),
                scaled ? slope : 1, scaled && Double.isFinite(intercept) ? intercept : 0, false).read(options)
                .withWarnings(warnings);
    }

    private static VoxelGrid grid(Path path, ByteBuffer header, List<String> warnings) throws VolumeException {
        int rank = header.getShort(40);
        if (rank < 2 || rank > 7) throw new VolumeException(path, "dim[0] is " + rank + ", not 2 to 7");
        long[] dims = new long[8];
        for (int d = 1; d <= rank; d++) dims[d] = header.getShort(40 + 2 * d);
        if (rank == 2) dims[3] = 1;
        for (int d = 4; d <= rank; d++) {
            if (dims[d] != 1) {
                throw new VolumeException(path, "dim[" + d + "] is " + dims[d] + "; only single 3D volumes are read");
            }
        }
        VoxelType type = voxelType(path, header.getShort(70));
        int bitpix = header.getShort(72);
        if (bitpix != 8 * type.bytes()) {
            throw new VolumeException(path, "bitpix " + bitpix + " does not match datatype " + type.label());
        }
        double[] spacing = new double[3];
        for (int d = 0; d < 3; d++) {
            double s = Math.abs(header.getFloat(76 + 4 * (d + 1)));
            spacing[d] = s > 0 && Double.isFinite(s) ? s : 1;
            if (spacing[d] != s) warnings.add("pixdim[" + (d + 1) + "] is " + s + ": spacing read as 1");
        }
        return VoxelGrid.checked(path, dims[1], dims[2], dims[3], type, spacing[0], spacing[1], spacing[2]);
    }

    private static VoxelType voxelType(Path path, int datatype) throws VolumeException {
        switch (datatype) {
            case 2: return VoxelType.UINT8;
            case 4: return VoxelType.INT16;
            case 8: return VoxelType.INT32;
            case 16: return VoxelType.FLOAT32;
            case 64: return VoxelType.FLOAT64;
            case 768: return VoxelType.UINT32;
            case 256: return VoxelType.INT8;
            case 512: return VoxelType.UINT16;
            default: throw new VolumeException(path, "datatype " + datatype
                    + " is not supported (2 uint8, 4 int16, 8 int32, 16 float32, 64 float64, 256 int8,"
                    + " 512 uint16, 768 uint32)");
        }
    }

    /** The image beside a pair's header: {@code x.hdr} or {@code x.hdr.gz} → {@code x.img} or {@code x.img.gz}. */
    private static Path imageFile(Path header) throws VolumeException {
        String name = header.getFileName().toString();
        String base = name.replaceFirst("(?i)\\.hdr(\\.gz)?$", "");
        for (String suffix : new String[] {".img", ".img.gz"}) {
            Path image = header.resolveSibling(base + suffix);
            if (Files.isRegularFile(image)) return image;
        }
        throw new VolumeException(header, "is the header of a NIfTI pair, but " + base + ".img is missing");
    }
}
