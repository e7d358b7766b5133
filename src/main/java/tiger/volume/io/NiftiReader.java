package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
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
 * NIfTI-1 and NIfTI-2, single file ({@code .nii}, magic {@code n+1}/{@code n+2}) or header/image pair ({@code .hdr}
 * + {@code .img}, magic {@code ni1}/{@code ni2}), and Analyze 7.5 pairs (a {@code .hdr} of the NIfTI-1 layout
 * without magic), any file gzip-compressed; little- or big-endian as {@code sizeof_hdr} tells. Physical values are
 * {@code scl_slope·stored + scl_inter} (Analyze: SPM's scale factor in {@code funused1}), with slope 0 meaning no
 * scaling as the standard says. Spacing is {@code |pixdim[1..3]|}; a zero or non-finite one (which some writers
 * leave) is read as 1 and a non-finite {@code scl_slope} as no scaling, each with a warning on the volume. A 4D
 * file is read one time point at a time, {@link ReadOptions#frame}. The volume's affine is the sform, else the
 * qform (see {@link NiftiHeader}); the renderers do not apply it yet.
 */
final class NiftiReader implements VolumeReader {
    private static final int MIN_SINGLE_FILE_OFFSET = 352, MIN_NIFTI2_OFFSET = 544;

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name =
                path.getFileName() == null ? "" : path.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".nii")
                || name.endsWith(".nii.gz")
                || NiftiHeader.hasMagic(head)
                || ((name.endsWith(".hdr") || name.endsWith(".hdr.gz")) && NiftiHeader.looksLike(head));
    }

    @Override
    public boolean readsTimePoints() {
        return true;
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        byte[] bytes;
        try (InputStream in = VolumeFiles.compressionOf(path).decode(VolumeFiles.open(path))) {
            bytes = in.readNBytes(NiftiHeader.NIFTI2_BYTES);
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        NiftiHeader header = NiftiHeader.parse(path, bytes);
        String name = path.getFileName().toString().toLowerCase(Locale.ROOT);
        if (header.kind() == NiftiHeader.Kind.ANALYZE && !(name.endsWith(".hdr") || name.endsWith(".hdr.gz"))) {
            throw new VolumeException(
                    path,
                    "magic is '" + new String(bytes, 344, 3, StandardCharsets.ISO_8859_1).trim()
                            + "', neither n+1 nor ni1: not a NIfTI-1 file (an Analyze 7.5 header, without magic, is a .hdr)");
        }
        List<String> warnings = new ArrayList<>();
        VoxelGrid grid = grid(path, header, warnings);
        long volumeBytes = grid.byteCount();
        long frame = TimePoints.pick(path, header.dims()[0] >= 4 ? Math.max(1, header.dims()[4]) : 1, options.frame());
        double offset = header.voxOffset();
        double lowest = header.kind().singleFile
                ? (header.kind() == NiftiHeader.Kind.NIFTI2_SINGLE ? MIN_NIFTI2_OFFSET : MIN_SINGLE_FILE_OFFSET)
                : 0;
        if (!(offset >= lowest) || offset != Math.rint(offset) || offset > Long.MAX_VALUE / 2) {
            throw new VolumeException(path, "vox_offset " + offset + " is not a valid whole byte offset");
        }
        double slope = header.slope(), intercept = header.intercept();
        boolean scaled = slope != 0 && Double.isFinite(slope);
        if (!Double.isFinite(slope)) warnings.add("scl_slope is " + slope + ": the data are read unscaled");
        if (scaled && !Double.isFinite(intercept)) warnings.add("scl_inter is " + intercept + ": read as 0");
        Path data = header.kind().singleFile ? path : imageFile(path);
        DataPart part = new DataPart(data, 0, VolumeFiles.compressionOf(data), (long) offset + frame * volumeBytes);
        Volume volume = VoxelSource.of(
                        path,
                        grid,
                        header.order(),
                        List.of(part),
                        scaled ? slope : 1,
                        scaled && Double.isFinite(intercept) ? intercept : 0,
                        false)
                .read(options)
                .withWarnings(warnings);
        return header.affine() == null ? volume : volume.withAffine(header.affine());
    }

    private static VoxelGrid grid(Path path, NiftiHeader header, List<String> warnings) throws VolumeException {
        long rank = header.dims()[0];
        if (rank < 2 || rank > 7) throw new VolumeException(path, "dim[0] is " + rank + ", not 2 to 7");
        long[] dims = new long[8];
        for (int d = 1; d <= rank; d++) dims[d] = header.dims()[d];
        if (rank == 2) dims[3] = 1;
        for (int d = 5; d <= rank; d++) {
            if (dims[d] != 1) {
                throw new VolumeException(
                        path,
                        "dim[" + d + "] is " + dims[d] + "; only 3D volumes and 4D series"
                                + " of them (one time point at a time, --frame T) are read");
            }
        }
        VoxelType type = voxelType(path, header.datatype(), header.kind() == NiftiHeader.Kind.ANALYZE);
        if (header.bitpix() != 8 * type.bytes()) {
            throw new VolumeException(path, "bitpix " + header.bitpix() + " does not match datatype " + type.label());
        }
        double[] spacing = new double[3];
        for (int d = 0; d < 3; d++) {
            double s = Math.abs(header.pixdim()[d + 1]);
            spacing[d] = s > 0 && Double.isFinite(s) ? s : 1;
            if (spacing[d] != s) warnings.add("pixdim[" + (d + 1) + "] is " + s + ": spacing read as 1");
        }
        return VoxelGrid.checked(path, dims[1], dims[2], dims[3], type, spacing[0], spacing[1], spacing[2]);
    }

    private static VoxelType voxelType(Path path, int datatype, boolean analyze) throws VolumeException {
        switch (analyze && datatype >= 256 ? -1 : datatype) {
            case 2:
                return VoxelType.UINT8;
            case 4:
                return VoxelType.INT16;
            case 8:
                return VoxelType.INT32;
            case 16:
                return VoxelType.FLOAT32;
            case 64:
                return VoxelType.FLOAT64;
            case 256:
                return VoxelType.INT8;
            case 512:
                return VoxelType.UINT16;
            case 768:
                return VoxelType.UINT32;
            default:
                throw new VolumeException(
                        path,
                        "datatype " + datatype + " is not supported (2 uint8, 4 int16,"
                                + " 8 int32, 16 float32, 64 float64"
                                + (analyze ? " in Analyze 7.5)" : ", 256 int8, 512 uint16, 768 uint32)"));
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
        throw new VolumeException(header, "is the header of a NIfTI or Analyze pair, but " + base + ".img is missing");
    }
}
