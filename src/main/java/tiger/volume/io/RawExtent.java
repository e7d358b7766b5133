package tiger.volume.io;

import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Locale;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Where the uncompressed voxels of a file lie, for a reader that maps them instead of loading them: a headerless
 * raw file described by {@code --raw}, or an NRRD with raw encoding whose header is attached ({@code .nrrd}) or
 * detached ({@code .nhdr} naming one data file). Unlike a {@link tiger.volume.Volume}, the grid may exceed 2 GiB;
 * each size is checked positive and below 2³¹ − 8, and the byte count is computed without overflow. That the file
 * holds those bytes is for the mapping reader to check, before it maps anything.
 *
 * @param file the file holding the voxels
 * @param offset the byte where voxel (0, 0, 0) starts
 * @param nx the size along x, in voxels
 * @param ny the size along y
 * @param nz the size along z
 * @param type the stored voxel type
 * @param order the byte order of multi-byte voxels
 * @param sx the spacing along x
 * @param sy the spacing along y
 * @param sz the spacing along z
 */
public record RawExtent(
        Path file,
        long offset,
        int nx,
        int ny,
        int nz,
        VoxelType type,
        ByteOrder order,
        double sx,
        double sy,
        double sz) {
    /** The largest size along one axis, as for a Zarr array. */
    public static final int MAX_SIDE = Integer.MAX_VALUE - 8;

    /** {@return the bytes of the voxels, from {@link #offset} on} */
    public long byteCount() {
        return (long) nx * ny * nz * type.bytes();
    }

    /**
     * Locates the voxels of {@code path}: a raw file when {@code options} give {@code --raw}, else an NRRD.
     *
     * @param path the raw file, or the NRRD's header
     * @param options the read options; only the raw layout is used
     * @return where the voxels lie
     * @throws VolumeException naming the file when it is compressed, is neither raw nor NRRD, or its header is
     *     refused
     */
    public static RawExtent of(Path path, ReadOptions options) throws VolumeException {
        if (options.raw().isPresent()) {
            RawLayout layout = options.raw().get();
            DataPart part = DataPart.sniffed(path);
            if (part.compression() != Compression.NONE) {
                throw new VolumeException(path, "is compressed; a memory-mapped read needs the raw file (gunzip it)");
            }
            long nz = layout.nz() != 0 ? layout.nz() : RawReader.slicesInFile(path, part, layout);
            return checked(
                    path, 0, new long[] {layout.nx(), layout.ny(), nz}, layout.type(), layout.order(), new double[] {
                        layout.sx(), layout.sy(), layout.sz()
                    });
        }
        String name = String.valueOf(path.getFileName()).toLowerCase(Locale.ROOT);
        if (!name.endsWith(".nrrd") && !name.endsWith(".nhdr")) {
            throw new VolumeException(
                    path,
                    "is neither an NRRD (.nrrd, .nhdr) nor described by --raw NX NY NZ TYPE ENDIAN;"
                            + " a memory-mapped read takes those two");
        }
        return NrrdReader.rawExtent(path);
    }

    /** The extent of {@code sizes} voxels of {@code type} at {@code offset} of {@code file}, checked. */
    static RawExtent checked(Path file, long offset, long[] sizes, VoxelType type, ByteOrder order, double[] s)
            throws VolumeException {
        for (long n : sizes) {
            if (n < 1 || n > MAX_SIDE) {
                throw new VolumeException(
                        file,
                        "dims " + sizes[0] + "x" + sizes[1] + "x" + sizes[2] + " must each lie in 1.." + MAX_SIDE);
            }
        }
        if ((double) sizes[0] * sizes[1] * sizes[2] * type.bytes() > Long.MAX_VALUE / 2) {
            throw new VolumeException(file, "dims " + sizes[0] + "x" + sizes[1] + "x" + sizes[2] + " are too large");
        }
        for (double v : s) {
            if (!(v > 0) || Double.isInfinite(v)) {
                throw new VolumeException(
                        file, "spacing " + s[0] + "x" + s[1] + "x" + s[2] + " must be positive and finite");
            }
        }
        if (offset < 0) throw new VolumeException(file, "voxel data would start at byte " + offset);
        return new RawExtent(
                file, offset, (int) sizes[0], (int) sizes[1], (int) sizes[2], type, order, s[0], s[1], s[2]);
    }
}
