package tiger.volume.io;

import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import tiger.math.Mat4;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * AFNI datasets: a text {@code .HEAD} ({@link AfniHeader}) beside a raw {@code .BRIK}, plain or {@code .BRIK.gz};
 * either file may be named. {@code DATASET_DIMENSIONS} gives the grid, {@code DATASET_RANK[1]} the sub-bricks
 * (time points, one read at a time, {@link ReadOptions#frame}), {@code BRICK_TYPES} their types (0 uint8, 1 int16,
 * 3 float32), {@code BRICK_FLOAT_FACS} their scale factors (0 meaning none), {@code BYTEORDER_STRING} the byte
 * order (little-endian without it, as on the machines that write them), {@code |DELTA|} the spacing. The affine is
 * nibabel's: {@code IJK_TO_DICOM_REAL} (AFNI's index to RAI millimetres) with x and y negated for RAS+; without it
 * AFNI's own from {@code ORIENT_SPECIFIC}, {@code ORIGIN} and {@code DELTA}.
 */
final class AfniReader implements VolumeReader {
    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name = path.getFileName() == null ? "" : path.getFileName().toString();
        return name.endsWith(".HEAD") || name.endsWith(".BRIK") || name.endsWith(".BRIK.gz");
    }

    @Override
    public boolean readsTimePoints() {
        return true;
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        String base = path.getFileName().toString().replaceFirst("\\.(HEAD|BRIK|BRIK\\.gz)$", "");
        Path headPath = path.resolveSibling(base + ".HEAD");
        if (!Files.isRegularFile(headPath)) {
            throw new VolumeException(path, "is an AFNI .BRIK, but its header " + base + ".HEAD is missing");
        }
        AfniHeader header = AfniHeader.read(headPath);
        if (header.whole("DATASET_RANK", 0) != 3) {
            throw new VolumeException(
                    headPath, "DATASET_RANK[0] is " + header.whole("DATASET_RANK", 0) + "; only 3D datasets are read");
        }
        long bricks = header.whole("DATASET_RANK", 1);
        if (bricks < 1)
            throw new VolumeException(headPath, "DATASET_RANK[1] is " + bricks + ": the dataset holds no sub-bricks");
        long frame = TimePoints.pick(headPath, bricks, options.frame());
        double[] delta = header.required("DELTA", 3);
        long[] dims = new long[3];
        for (int d = 0; d < 3; d++) dims[d] = header.whole("DATASET_DIMENSIONS", d);
        header.required("BRICK_TYPES", (int) bricks);
        long offset = 0;
        VoxelGrid grid = null;
        for (int b = 0; b <= frame; b++) {
            grid = VoxelGrid.checked(
                    headPath,
                    dims[0],
                    dims[1],
                    dims[2],
                    voxelType(headPath, header.whole("BRICK_TYPES", b)),
                    Math.abs(delta[0]),
                    Math.abs(delta[1]),
                    Math.abs(delta[2]));
            if (b < frame) offset += grid.byteCount();
        }
        double[] factors = header.numbers("BRICK_FLOAT_FACS");
        double factor = factors != null && frame < factors.length ? factors[(int) frame] : 0;
        if (!Double.isFinite(factor)) {
            throw new VolumeException(headPath, "BRICK_FLOAT_FACS[" + frame + "] is " + factor + ", not a number");
        }
        Path brik = brik(headPath, base);
        DataPart part = new DataPart(brik, 0, VolumeFiles.compressionOf(brik), offset);
        Volume volume = VoxelSource.of(
                        headPath, grid, byteOrder(header, headPath), List.of(part), factor != 0 ? factor : 1, 0, false)
                .read(options);
        Mat4 affine = affine(header, delta);
        return affine == null ? volume : volume.withAffine(affine);
    }

    private static ByteOrder byteOrder(AfniHeader header, Path headPath) throws VolumeException {
        String order = header.string("BYTEORDER_STRING");
        if (order == null || order.equals("LSB_FIRST")) return ByteOrder.LITTLE_ENDIAN;
        if (order.equals("MSB_FIRST")) return ByteOrder.BIG_ENDIAN;
        throw new VolumeException(headPath, "BYTEORDER_STRING is '" + order + "', neither LSB_FIRST nor MSB_FIRST");
    }

    /** Index to RAS+, null when the header has neither form or a value is not finite. */
    private static Mat4 affine(AfniHeader header, double[] delta) throws VolumeException {
        double[] rai = new double[12];
        double[] real = header.numbers("IJK_TO_DICOM_REAL");
        double[] orient = header.numbers("ORIENT_SPECIFIC"), origin = header.numbers("ORIGIN");
        if (real != null && real.length >= 12) {
            System.arraycopy(real, 0, rai, 0, 12);
        } else if (orient != null && orient.length >= 3 && origin != null && origin.length >= 3) {
            // axis d runs along RAI axis code/2 (0, 1: x; 2, 3: y; 4, 5: z); ORIGIN and DELTA are signed along it
            for (int d = 0; d < 3; d++) {
                long code = header.whole("ORIENT_SPECIFIC", d);
                if (code < 0 || code > 5) return null;
                int row = (int) code / 2;
                rai[4 * row + d] = delta[d];
                rai[4 * row + 3] = origin[d];
            }
        } else {
            return null;
        }
        double[] rows = new double[16];
        for (int n = 0; n < 12; n++) rows[n] = n < 8 ? -rai[n] : rai[n];
        rows[15] = 1;
        for (double x : rows) if (!Double.isFinite(x)) return null;
        return Mat4.ofRows(rows);
    }

    private static Path brik(Path headPath, String base) throws VolumeException {
        for (String suffix : new String[] {".BRIK", ".BRIK.gz"}) {
            Path brik = headPath.resolveSibling(base + suffix);
            if (Files.isRegularFile(brik)) return brik;
        }
        throw new VolumeException(
                headPath, "is an AFNI header, but its data " + base + ".BRIK (or .BRIK.gz) is missing");
    }

    private static VoxelType voxelType(Path path, long type) throws VolumeException {
        if (type == 0) return VoxelType.UINT8;
        if (type == 1) return VoxelType.INT16;
        if (type == 3) return VoxelType.FLOAT32;
        throw new VolumeException(
                path,
                "BRICK_TYPES holds " + type + "; only 0 (uint8), 1 (int16) and 3 (float32) sub-bricks are read"
                        + (type == 5 ? ", not complex ones" : ""));
    }
}
