package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.FloatBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import tiger.math.Mat4;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.NetcdfHeader.Attribute;
import tiger.volume.io.NetcdfHeader.Variable;

/**
 * MINC 1 {@code .mnc} (NetCDF classic, {@link NetcdfHeader}): the {@code image} variable, whose last three
 * dimensions are {@code xspace}, {@code yspace}, {@code zspace} in any order (the fastest is the volume's x) and
 * one more before them a 4D file's time, read one point at a time ({@link ReadOptions#frame}). Integer images are
 * read as float32 physical values, as nibabel's MINC 1 reader gives them: each stored value clipped to the
 * image's {@code valid_range} (or {@code valid_min}/{@code valid_max}, else its type's range) and mapped linearly
 * onto {@code image-min..image-max}, which may hold one pair per slice (or per time point and slice); without them
 * 0..1, the MINC default. {@code signtype} says signed or unsigned (default: unsigned bytes, signed wider types).
 * Float images are read as stored. The affine takes each spatial dimension variable's {@code step},
 * {@code start} and {@code direction_cosines} (MINC world coordinates are RAS+ millimetres). MINC 2 files are HDF5
 * and refused, naming a converter.
 */
final class MincReader implements VolumeReader {
    /** The most header bytes read: MINC 1 headers are a few kilobytes, a long history included. */
    private static final int MAX_HEADER_BYTES = 1 << 22;

    private static final byte[] HDF5_MAGIC = {(byte) 0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    private static final List<String> SPATIAL = List.of("xspace", "yspace", "zspace");

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return NetcdfHeader.hasMagic(head) || (isMnc(path) && startsWith(head, HDF5_MAGIC));
    }

    @Override
    public boolean readsTimePoints() {
        return true;
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        long size = VolumeFiles.size(path);
        byte[] bytes;
        try (InputStream in = VolumeFiles.open(path)) {
            bytes = in.readNBytes((int) Math.min(size, MAX_HEADER_BYTES));
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        if (startsWith(bytes, HDF5_MAGIC)) {
            throw new VolumeException(
                    path,
                    "is MINC 2 (HDF5), which Tiger does not read: convert it to MINC 1 with"
                            + " 'mincconvert IN OUT' (minc-tools) or to NIfTI with 'mnc2nii IN OUT'");
        }
        NetcdfHeader header = NetcdfHeader.parse(path, bytes, size);
        Variable image = header.variable("image")
                .orElseThrow(() ->
                        new VolumeException(path, "is a NetCDF file without an 'image' variable: not a MINC 1 volume"));
        List<String> names = header.dimensionNames(image);
        long[] shape = header.shape(image);
        int rank = names.size();
        if (rank < 3 || rank > 4 || !Set.copyOf(names.subList(rank - 3, rank)).equals(Set.copyOf(SPATIAL))) {
            throw new VolumeException(
                    path,
                    "image has dimensions " + names + "; only xspace, yspace, zspace (in any order),"
                            + " with one more (time) before them, are read");
        }
        if (Arrays.stream(shape).anyMatch(n -> n == 0)) {
            throw new VolumeException(path, "image runs along NetCDF's record dimension, which MINC 1 images do not");
        }
        long frames = rank == 4 ? shape[0] : 1;
        if (options.frame() >= frames) {
            throw new VolumeException(
                    path,
                    "holds " + frames + " time point(s); --frame takes 0 to " + (frames - 1) + ", not "
                            + options.frame());
        }
        Variable[] axes = new Variable[3];
        double[] spacing = new double[3];
        for (int a = 0; a < 3; a++) {
            String name = names.get(rank - 1 - a);
            axes[a] = header.variable(name).orElse(null);
            if (axes[a] != null && text(axes[a], "spacing").equals("irregular")) {
                throw new VolumeException(path, name + " is irregularly spaced; only regular grids are read");
            }
            spacing[a] = Math.abs(number(axes[a], "step", 1));
        }
        VoxelType type = voxelType(path, image);
        VoxelGrid grid = VoxelGrid.checked(
                path, shape[rank - 1], shape[rank - 2], shape[rank - 3], type, spacing[0], spacing[1], spacing[2]);
        long frameBytes = grid.byteCount();
        long start = image.begin() + options.frame() * frameBytes;
        if (frames > (size - image.begin()) / frameBytes) { // division: frames times a frame may overflow
            throw new VolumeException(
                    path,
                    "image of " + frames + " x " + grid + " from byte " + image.begin() + " runs past the file's "
                            + size + " bytes (truncated?)");
        }
        Mat4 affine = affine(path, names.subList(rank - 3, rank), axes);
        Volume volume = !type.isInteger()
                ? VoxelSource.of(
                                path,
                                grid,
                                ByteOrder.BIG_ENDIAN,
                                List.of(new DataPart(path, 0, Compression.NONE, start)),
                                1,
                                0,
                                false)
                        .read(options)
                : scaled(path, header, image, grid, start, options);
        return volume.withAffine(affine);
    }

    /** Reads an integer image slice by slice into float32, clipped to the valid range and scaled per slice. */
    private static Volume scaled(
            Path path, NetcdfHeader header, Variable image, VoxelGrid grid, long start, ReadOptions options)
            throws VolumeException {
        double[] valid = validRange(path, image, grid.type());
        MincSliceScale max = MincSliceScale.of(path, header, image, "image-max", 1, grid.nz(), options.frame());
        MincSliceScale min = MincSliceScale.of(path, header, image, "image-min", 0, grid.nz(), options.frame());
        Volume.Builder builder = Volume.builder(grid.nx(), grid.ny(), grid.nz(), VoxelType.FLOAT32)
                .spacing(grid.sx(), grid.sy(), grid.sz());
        FloatBuffer out = builder.allocate().asFloatBuffer();
        int sliceVoxels = grid.nx() * grid.ny();
        ByteBuffer slice = ByteBuffer.allocate((int) grid.sliceBytes()).order(ByteOrder.BIG_ENDIAN);
        try (FileChannel channel = FileChannel.open(path, StandardOpenOption.READ)) {
            for (int z = 0; z < grid.nz(); z++) {
                options.progress().report("reading", (double) z / grid.nz());
                slice.clear();
                long at = start + z * grid.sliceBytes();
                while (slice.hasRemaining()) {
                    if (channel.read(slice, at + slice.position()) < 0) {
                        throw new VolumeException(path, "file ends early, in image slice " + z + " (truncated?)");
                    }
                }
                slice.flip();
                double lo = min.at(z), hi = max.at(z);
                double slope = (hi - lo) / (valid[1] - valid[0]), intercept = lo - valid[0] * slope;
                for (int v = 0; v < sliceVoxels; v++) {
                    double raw = Math.max(valid[0], Math.min(valid[1], stored(slice, grid.type())));
                    out.put((float) (raw * slope + intercept));
                }
            }
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        return builder.build();
    }

    /** The next stored value of {@code slice}, of the image's integer type. */
    private static double stored(ByteBuffer slice, VoxelType type) {
        switch (type) {
            case INT8:
                return slice.get();
            case UINT8:
                return slice.get() & 0xff;
            case INT16:
                return slice.getShort();
            case UINT16:
                return slice.getShort() & 0xffff;
            case INT32:
                return slice.getInt();
            default:
                return Integer.toUnsignedLong(slice.getInt());
        }
    }

    private static VoxelType voxelType(Path path, Variable image) throws VolumeException {
        String sign = text(image, "signtype");
        boolean signed = sign.isEmpty() ? image.type() != NetcdfHeader.Type.BYTE : sign.startsWith("signed");
        if (!sign.isEmpty() && !signed && !sign.startsWith("unsigned")) {
            throw new VolumeException(path, "image signtype is '" + sign + "', neither signed__ nor unsigned");
        }
        switch (image.type()) {
            case BYTE:
                return signed ? VoxelType.INT8 : VoxelType.UINT8;
            case SHORT:
                return signed ? VoxelType.INT16 : VoxelType.UINT16;
            case INT:
                return signed ? VoxelType.INT32 : VoxelType.UINT32;
            case FLOAT:
                return VoxelType.FLOAT32;
            case DOUBLE:
                return VoxelType.FLOAT64;
            default:
                throw new VolumeException(path, "image holds characters, not numbers");
        }
    }

    /** {@code valid_range}, else {@code valid_min}/{@code valid_max}, else the type's range; within that range. */
    private static double[] validRange(Path path, Variable image, VoxelType type) throws VolumeException {
        double[] range = image.attribute("valid_range").map(Attribute::numbers).orElse(new double[] {
            number(image, "valid_min", lowest(type)), number(image, "valid_max", highest(type))
        });
        if (range.length != 2 || !(range[0] < range[1])) {
            throw new VolumeException(path, "image valid_range should be two numbers, low < high");
        }
        if (range[0] < lowest(type) || range[1] > highest(type)) {
            throw new VolumeException(
                    path,
                    "image valid_range " + range[0] + ".." + range[1] + " is outside the " + type.label()
                            + " range of its values");
        }
        return range;
    }

    /**
     * Column {@code a} of the affine is dimension {@code a}'s direction cosines times its step, and the origin the
     * sum of each one's cosines times its start, as MINC defines world coordinates.
     */
    private static Mat4 affine(Path path, List<String> names, Variable[] axes) throws VolumeException {
        double[] m = new double[16];
        m[15] = 1;
        for (int a = 0; a < 3; a++) {
            String name = names.get(2 - a);
            double[] cosines = {0, 0, 0};
            cosines[SPATIAL.indexOf(name)] = 1;
            if (axes[a] != null && axes[a].attribute("direction_cosines").isPresent()) {
                cosines = axes[a].attribute("direction_cosines").get().numbers();
            }
            double step = number(axes[a], "step", 1), start = number(axes[a], "start", 0);
            if (cosines.length != 3 || !Double.isFinite(step + start + cosines[0] + cosines[1] + cosines[2])) {
                throw new VolumeException(path, name + " should have finite step, start and three direction_cosines");
            }
            for (int r = 0; r < 3; r++) {
                m[r * 4 + a] = cosines[r] * step;
                m[r * 4 + 3] += cosines[r] * start;
            }
        }
        return Mat4.ofRows(m);
    }

    private static double lowest(VoxelType integer) {
        return integer.isSigned() ? -Math.pow(2, 8 * integer.bytes() - 1) : 0;
    }

    private static double highest(VoxelType integer) {
        return Math.pow(2, 8 * integer.bytes() - (integer.isSigned() ? 1 : 0)) - 1;
    }

    private static String text(Variable v, String name) {
        return v.attribute(name).map(Attribute::text).orElse("").trim().toLowerCase(Locale.ROOT);
    }

    /** The first number of attribute {@code name} of {@code v}, or {@code otherwise} without one. */
    private static double number(Variable v, String name, double otherwise) {
        if (v == null) return otherwise;
        double[] numbers = v.attribute(name).map(Attribute::numbers).orElse(new double[0]);
        return numbers.length > 0 ? numbers[0] : otherwise;
    }

    private static boolean isMnc(Path path) {
        return path.getFileName() != null
                && path.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".mnc");
    }

    private static boolean startsWith(byte[] head, byte[] magic) {
        if (head.length < magic.length) return false;
        for (int i = 0; i < magic.length; i++) if (head[i] != magic[i]) return false;
        return true;
    }
}
