package tiger.volume.io;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;
import tiger.volume.VolumeException;
import tiger.volume.io.NetcdfHeader.Variable;

/**
 * One of MINC's {@code image-max} and {@code image-min} for the slices of one time point: a scalar, one value per
 * time point, or one per slice (and time point), as the variable's dimensions, the image's first ones, say.
 */
final class MincSliceScale {
    private final double[] values;
    private final boolean perSlice;

    private MincSliceScale(double[] values, boolean perSlice) {
        this.values = values;
        this.perSlice = perSlice;
    }

    /**
     * @param name {@code image-max} or {@code image-min}
     * @param otherwise the value without the variable (MINC's defaults: 1 and 0)
     * @param slices the image's slices per time point
     * @param frame the time point read
     * @throws VolumeException if the variable's dimensions are not the image's first ones, ending at or before the
     *     slowest spatial one, or its values lie past the file's end or beyond float32's range
     */
    static MincSliceScale of(
            Path path, NetcdfHeader header, Variable image, String name, double otherwise, int slices, int frame)
            throws VolumeException {
        Variable scale = header.variable(name).orElse(null);
        if (scale == null) return new MincSliceScale(new double[] {otherwise}, false);
        List<String> imageDims = header.dimensionNames(image), dims = header.dimensionNames(scale);
        int leading = imageDims.size() - 3;
        if (dims.size() > leading + 1 || !imageDims.subList(0, dims.size()).equals(dims)) {
            throw new VolumeException(
                    path,
                    name + " has dimensions " + dims + "; MINC scales whole slices, so they must be the first of"
                            + " the image's " + imageDims + " up to its slowest spatial one");
        }
        boolean perSlice = dims.size() == leading + 1;
        long first = (dims.size() > 0 && leading > 0 ? frame : 0) * (perSlice ? slices : 1);
        double[] values = read(path, scale, first, perSlice ? slices : 1);
        for (double v : values) {
            // the volume holds float32 values between image-min and image-max
            if (!(Math.abs(v) <= Float.MAX_VALUE)) {
                throw new VolumeException(path, name + " holds " + v + ", not a number float32 can hold");
            }
        }
        return new MincSliceScale(values, perSlice);
    }

    /** The value for slice {@code z} of the time point. */
    double at(int z) {
        return values[perSlice ? z : 0];
    }

    /** Reads {@code count} values of {@code scale} from index {@code first}, checked to lie within the file. */
    private static double[] read(Path path, Variable scale, long first, int count) throws VolumeException {
        NetcdfHeader.Type type = scale.type();
        if (type == NetcdfHeader.Type.CHAR) throw new VolumeException(path, scale.name() + " holds characters");
        long at = scale.begin() + first * type.bytes;
        ByteBuffer bytes = ByteBuffer.allocate(count * type.bytes).order(ByteOrder.BIG_ENDIAN);
        try (FileChannel channel = FileChannel.open(path, StandardOpenOption.READ)) {
            if (at + bytes.capacity() > channel.size()) {
                throw new VolumeException(
                        path, scale.name() + "'s values lie past the file's end at byte " + channel.size());
            }
            while (bytes.hasRemaining()) {
                if (channel.read(bytes, at + bytes.position()) < 0) break;
            }
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        bytes.flip();
        double[] values = new double[count];
        for (int v = 0; v < count; v++) values[v] = NetcdfHeader.value(bytes, type);
        return values;
    }
}
