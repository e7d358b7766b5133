package tiger.render;

import java.nio.ByteBuffer;
import tiger.core.TextureFormat;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * How a volume's stored values become texels of a format and how a filtered read of them maps back to the contract's
 * normalized value: the encodings {@link VolumeTexture} describes, shared by the one-texture volume and the bricks of
 * {@link BrickAtlas}, so that both read the same numbers.
 */
final class TexelEncoding {
    private final VoxelType type;
    private final TextureFormat format;
    private final double slope, intercept;
    /** The power of two float32 data is multiplied by on upload (1 for integer data). */
    private final double floatScale;

    /**
     * The encoding of {@code volume}'s values in {@code format}.
     * @throws IllegalArgumentException when the volume's type does not fit {@code format}
     */
    TexelEncoding(Volume volume, TextureFormat format) {
        this(volume.type(), volume.slope(), volume.intercept(), ValueRange.of(volume), format);
    }

    /**
     * The encoding in {@code format} of values of {@code type} whose rescale is {@code slope·s + intercept} and
     * whose physical values lie in {@code range} (which sets float data's power-of-two scale).
     * @throws IllegalArgumentException when the type does not fit {@code format}
     */
    TexelEncoding(VoxelType type, double slope, double intercept, ValueRange range, TextureFormat format) {
        this.type = type;
        boolean fits = format == TextureFormat.R32F
                || (format == TextureFormat.R16 && type.isInteger() && type.bytes() <= 2)
                || (format == TextureFormat.R8 && type.bytes() == 1);
        if (!fits) throw new IllegalArgumentException(type.label() + " data cannot be uploaded as " + format);
        this.format = format;
        this.slope = slope;
        this.intercept = intercept;
        double largest = Math.max(Math.abs(range.lo() - intercept), Math.abs(range.hi() - intercept))
                / Math.abs(slope); // the largest stored magnitude
        floatScale = !type.isInteger() && largest > 0 ? Math.scalb(1.0, -Math.getExponent(largest)) : 1;
    }

    /** {@return the texel format} */
    TextureFormat format() {
        return format;
    }

    /** {@return whether the texels are the stored bytes as they are, so no conversion is needed} */
    boolean isIdentity() {
        return (type == VoxelType.FLOAT32 && floatScale == 1)
                || (type == VoxelType.UINT16 && format == TextureFormat.R16)
                || (type == VoxelType.UINT8 && format == TextureFormat.R8);
    }

    /**
     * Converts {@code voxels} stored values of {@code in} (little-endian, from index 0) into texels at {@code out}'s
     * position, which it advances.
     */
    void encode(ByteBuffer in, int voxels, ByteBuffer out) {
        if (type.isInteger() && format == TextureFormat.R32F) {
            encodeIntegersAsFloat(in, voxels, out);
            return;
        }
        switch (type) {
            case UINT8:
                for (int i = 0; i < voxels; i++) out.putShort((short) ((in.get(i) & 0xFF) * 257));
                break;
            case INT8:
                if (format == TextureFormat.R8) {
                    for (int i = 0; i < voxels; i++) out.put((byte) (in.get(i) ^ 0x80));
                } else {
                    for (int i = 0; i < voxels; i++) out.putShort((short) (((in.get(i) ^ 0x80) & 0xFF) * 257));
                }
                break;
            case INT16:
                for (int i = 0; i < voxels; i++) out.putShort((short) (in.getShort(2 * i) ^ 0x8000));
                break;
            case FLOAT32:
                for (int i = 0; i < voxels; i++) out.putFloat((float) (in.getFloat(4 * i) * floatScale));
                break;
            case FLOAT64:
                for (int i = 0; i < voxels; i++) out.putFloat((float) (in.getDouble(8 * i) * floatScale));
                break;
            default:
                throw new AssertionError(type);
        }
    }

    /** The stored integers as floats (exact for 8 and 16 bits and 32-bit values up to 2^24 in magnitude). */
    private void encodeIntegersAsFloat(ByteBuffer in, int voxels, ByteBuffer out) {
        switch (type) {
            case UINT8:
                for (int i = 0; i < voxels; i++) out.putFloat(in.get(i) & 0xFF);
                break;
            case INT8:
                for (int i = 0; i < voxels; i++) out.putFloat(in.get(i));
                break;
            case UINT16:
                for (int i = 0; i < voxels; i++) out.putFloat(in.getShort(2 * i) & 0xFFFF);
                break;
            case INT16:
                for (int i = 0; i < voxels; i++) out.putFloat(in.getShort(2 * i));
                break;
            case INT32:
                for (int i = 0; i < voxels; i++) out.putFloat(in.getInt(4 * i));
                break;
            case UINT32:
                for (int i = 0; i < voxels; i++) out.putFloat(in.getInt(4 * i) & 0xFFFFFFFFL);
                break;
            default:
                throw new AssertionError(type);
        }
    }

    /**
     * The (scale, offset) that take a texture read to the normalized value for {@code range}: a read {@code t}
     * stands for the stored value {@code s = a·t + b} of the encoding, the physical value is
     * {@code slope·s + intercept}, and {@code v = (r − lo)/(hi − lo)}. A constant range maps to 0.
     * @param range the normalization range
     * @return {scale, offset}
     */
    float[] valueMapping(ValueRange range) {
        double a, b;
        switch (format == TextureFormat.R32F ? VoxelType.FLOAT32 : type) {
            case UINT8:
                a = 255;
                b = 0;
                break;
            case INT8:
                a = 255;
                b = -128;
                break;
            case UINT16:
                a = 65535;
                b = 0;
                break;
            case INT16:
                a = 65535;
                b = -32768;
                break;
            default:
                a = 1 / floatScale;
                b = 0;
        }
        if (range.isEmpty()) return new float[] {0, 0};
        double w = range.hi() - range.lo();
        return new float[] {(float) (slope * a / w), (float) ((slope * b + intercept - range.lo()) / w)};
    }
}
