package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import tiger.math.Mat4;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * FreeSurfer MGH ({@code .mgh}) and its gzip-compressed form ({@code .mgz}, {@code .mgh.gz}): a big-endian header
 * of version, four dims (the fourth the time points, one read at a time, {@link ReadOptions#frame}), type,
 * goodRASFlag, spacing, direction cosines Mdc and the RAS+ centre c_ras, then the voxels from byte 284. The affine
 * is nibabel's: columns Mdc·spacing, translation c_ras − M·dims/2; with goodRASFlag 0 it is nibabel's default
 * ({@link #DEFAULT_MDC}, spacing 1, centred on 0).
 */
final class MghReader implements VolumeReader {
    private static final int HEADER_BYTES = 90, DATA_OFFSET = 284;
    /**
     * The Mdc that nibabel, the reference reader, assumes when goodRASFlag is 0: axes to L, S and P (FreeSurfer's
     * own default is LIA; the conformance harness compares with nibabel).
     */
    private static final double[] DEFAULT_MDC = {-1, 0, 0, 0, 0, 1, 0, -1, 0};

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name =
                path.getFileName() == null ? "" : path.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".mgh") || name.endsWith(".mgz") || name.endsWith(".mgh.gz");
    }

    @Override
    public boolean readsTimePoints() {
        return true;
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        Compression compression = VolumeFiles.compressionOf(path);
        byte[] bytes;
        try (InputStream in = compression.decode(VolumeFiles.open(path))) {
            bytes = in.readNBytes(HEADER_BYTES);
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        if (bytes.length < HEADER_BYTES) {
            throw new VolumeException(path, "is shorter than the " + HEADER_BYTES + "-byte MGH header");
        }
        ByteBuffer h = ByteBuffer.wrap(bytes).order(ByteOrder.BIG_ENDIAN);
        if (h.getInt(0) != 1) throw new VolumeException(path, "MGH version is " + h.getInt(0) + ", not 1");
        long[] dims = new long[4];
        for (int d = 0; d < 4; d++) dims[d] = h.getInt(4 + 4 * d);
        if (dims[3] < 1) throw new VolumeException(path, "holds " + dims[3] + " time points (dims[3]), not 1 or more");
        boolean goodRas = h.getShort(28) != 0;
        double[] spacing = new double[3], mdc = new double[9], centre = new double[3];
        for (int d = 0; d < 3; d++) {
            spacing[d] = goodRas ? h.getFloat(30 + 4 * d) : 1;
            centre[d] = goodRas ? h.getFloat(78 + 4 * d) : 0;
        }
        for (int n = 0; n < 9; n++) mdc[n] = goodRas ? h.getFloat(42 + 4 * n) : DEFAULT_MDC[n];
        VoxelGrid grid = VoxelGrid.checked(
                path, dims[0], dims[1], dims[2], voxelType(path, h.getInt(20)), spacing[0], spacing[1], spacing[2]);
        long frame = TimePoints.pick(path, dims[3], options.frame());
        DataPart part = new DataPart(path, 0, compression, DATA_OFFSET + frame * grid.byteCount());
        Volume volume = VoxelSource.of(path, grid, ByteOrder.BIG_ENDIAN, List.of(part), 1, 0, false)
                .read(options);
        Mat4 affine = affine(dims, spacing, mdc, centre);
        return affine == null ? volume : volume.withAffine(affine);
    }

    /**
     * Index to RAS+: column {@code d} is Mdc's row {@code d} (the direction of axis {@code d}) times its spacing;
     * the translation puts voxel dims/2 at {@code centre}. Null when a value is not finite.
     */
    private static Mat4 affine(long[] dims, double[] spacing, double[] mdc, double[] centre) {
        double[] rows = new double[16];
        for (int r = 0; r < 3; r++) {
            double shift = 0;
            for (int c = 0; c < 3; c++) {
                rows[4 * r + c] = mdc[3 * c + r] * spacing[c];
                shift += rows[4 * r + c] * dims[c] / 2.0;
            }
            rows[4 * r + 3] = centre[r] - shift;
        }
        rows[15] = 1;
        for (double x : rows) if (!Double.isFinite(x)) return null;
        return Mat4.ofRows(rows);
    }

    private static VoxelType voxelType(Path path, int type) throws VolumeException {
        switch (type) {
            case 0:
                return VoxelType.UINT8;
            case 1:
                return VoxelType.INT32;
            case 3:
                return VoxelType.FLOAT32;
            case 4:
                return VoxelType.INT16;
            case 10:
                return VoxelType.UINT16;
            default:
                throw new VolumeException(
                        path,
                        "MGH type " + type + " is not supported (0 uint8, 1 int32, 3 float32, 4 int16, 10 uint16)");
        }
    }
}
