package tiger.render;

import com.jogamp.opengl.GL3ES3;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.HashMap;
import java.util.Map;
import java.util.Optional;
import tiger.core.Pass;
import tiger.core.Texture3D;
import tiger.core.TextureFormat;
import tiger.core.Uniforms;
import tiger.math.Mat4;
import tiger.volume.GradientVolume;
import tiger.volume.TaskProgress;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * A {@link Volume} uploaded to a {@link Texture3D} without losing precision, and the affine map from a texture
 * read {@code t} to the contract's normalized value {@code v = clamp(t·scale + offset, 0, 1)}.
 * <p>
 * Encodings: integer data as R32F holding the stored values, while that texture fits {@link #FLOAT_BUDGET_BYTES}
 * (exact, and a dense frame on llvmpipe took 13% less time than from R16, which it converts per texel); above it,
 * 16-bit data as R16 and 8-bit data as R16 with each value times 257 (exact, half the memory; llvmpipe rounds
 * filtered R8 reads to 8 bits), signed values shifted to unsigned by flipping the sign bit, undone in the map;
 * 8-bit data as R8 when asked. Float32 as R32F, times a power of two that brings the largest magnitude to [1, 2)
 * (exact, and neither ±3.4e38 overflows when filtered nor subnormal data is flushed to zero). The types a float
 * cannot hold ({@link VoxelType#fitsFloat}) go as R32F whatever their size, rounded to the nearest float: int32
 * and uint32 exact up to 2^24 in magnitude, then within 2^-24 of the value; float64 scaled by its power of two
 * like float32, then within 2^-24 relative (docs/formats.md gives the measured loss). Slabs of slices are
 * converted and uploaded in turn, so no second full copy of the volume is made. GL reads client shorts and floats
 * in native order, which is little-endian on every platform JOGL's natives support (x64 and aarch64), the order a
 * Volume stores.
 */
public final class VolumeTexture implements SampledVolume {
    private static final int SLAB_BYTES = 8 << 20;
    /** Integer volumes whose float texture would be larger than this are uploaded in their 16-bit form. */
    public static final long FLOAT_BUDGET_BYTES = 256L << 20;

    private final Texture3D texture = new Texture3D("volume");
    private final Volume volume;
    private final Map<Integer, BlockGrid> blockGrids = new HashMap<>(); // by margin
    private final TextureFormat format;
    private final TexelEncoding encoding;

    /**
     * A texture for {@code volume} in {@code format}: R32F for any type, R16 for integer types, R8 for 8-bit
     * types. Call {@link #upload}.
     * @param volume the volume
     * @param format R32F, R16 or R8
     * @throws IllegalArgumentException when the volume's type does not fit {@code format}
     */
    public VolumeTexture(Volume volume, TextureFormat format) {
        this.volume = volume;
        this.format = format;
        encoding = new TexelEncoding(volume, format);
    }

    /**
     * A texture for {@code volume} in its {@link #defaultFormat}, or R8 for 8-bit data when {@code eightBitAsR8}.
     * @param volume the volume
     * @param eightBitAsR8 whether 8-bit data is stored as R8
     */
    public VolumeTexture(Volume volume, boolean eightBitAsR8) {
        this(volume, eightBitAsR8 && volume.type().bytes() == 1 ? TextureFormat.R8 : defaultFormat(volume));
    }

    /**
     * A texture for {@code volume} in its {@link #defaultFormat}.
     * @param volume the volume
     */
    public VolumeTexture(Volume volume) {
        this(volume, defaultFormat(volume));
    }

    /**
     * {@return R32F while the float texture fits {@link #FLOAT_BUDGET_BYTES} (and always for 32- and 64-bit data), else
     * R16}
     * @param volume the volume
     */
    public static TextureFormat defaultFormat(Volume volume) {
        return defaultFormat(volume.type(), volume.voxelCount());
    }

    /**
     * {@return the format {@link #defaultFormat(Volume)} picks for {@code texels} texels of {@code type}}
     * @param type the stored type
     * @param texels the texture's texels
     */
    public static TextureFormat defaultFormat(VoxelType type, long texels) {
        return !type.fitsFloat() || type == VoxelType.FLOAT32 || texels * Float.BYTES <= FLOAT_BUDGET_BYTES
                ? TextureFormat.R32F
                : TextureFormat.R16;
    }

    /** {@return the format the volume is uploaded as} */
    public TextureFormat format() {
        return format;
    }

    /**
     * Allocates the texture and uploads the voxels slab by slab; call on the GL thread.
     * @param gl the context's GL, current on this thread
     */
    public void upload(GL3ES3 gl) {
        TextureFormat f = format;
        texture.loadData(gl, volume.nx(), volume.ny(), volume.nz(), f);
        int sliceVoxels = volume.nx() * volume.ny();
        int sliceBytesOut = sliceVoxels * f.bytesPerTexel();
        int slab = Math.max(1, Math.min(volume.nz(), SLAB_BYTES / Math.max(1, sliceBytesOut)));
        ByteBuffer src = volume.data();
        boolean direct = encoding.isIdentity();
        ByteBuffer converted =
                direct ? null : ByteBuffer.allocateDirect(slab * sliceBytesOut).order(ByteOrder.nativeOrder());
        int inBytes = volume.type().bytes();
        for (int k = 0; k < volume.nz(); k += slab) {
            int count = Math.min(slab, volume.nz() - k);
            src.limit((k + count) * sliceVoxels * inBytes).position(k * sliceVoxels * inBytes);
            ByteBuffer in = src.slice().order(ByteOrder.LITTLE_ENDIAN);
            if (direct) {
                texture.loadSlices(gl, k, count, in);
            } else {
                converted.clear();
                encoding.encode(in, count * sliceVoxels, converted);
                converted.flip();
                texture.loadSlices(gl, k, count, converted);
            }
        }
    }

    /**
     * The (scale, offset) that take a texture read to the normalized value for {@code range}: a read {@code t}
     * stands for the stored value {@code s = a·t + b} of the encoding, the physical value is
     * {@code slope·s + intercept}, and {@code v = (r − lo)/(hi − lo)}. A constant range maps to 0.
     * @param range the normalization range
     * @return {scale, offset}
     */
    @Override
    public float[] valueMapping(ValueRange range) {
        return encoding.valueMapping(range);
    }

    /** {@return the GL texture} */
    public Texture3D texture() {
        return texture;
    }

    @Override
    public boolean bricked() {
        return false;
    }

    @Override
    public int level() {
        return 0;
    }

    @Override
    public void bindTo(Pass pass) {
        pass.input("volume", texture);
    }

    @Override
    public void prepareFrame(GL3ES3 gl, RenderSettings s, Mat4 model) {}

    @Override
    public void setUniforms(Uniforms u) {}

    @Override
    public int readReach() {
        return 0;
    }

    /** {@return the volume it holds} */
    public Volume volume() {
        return volume;
    }

    @Override
    public int[] dimensions() {
        return new int[] {volume.nx(), volume.ny(), volume.nz()};
    }

    @Override
    public VolumeBox box() {
        return VolumeBox.of(volume);
    }

    @Override
    public ValueRange valueRange() {
        return ValueRange.of(volume);
    }

    @Override
    public Optional<ValueRange> valueBounds() {
        return Optional.of(ValueRange.of(volume));
    }

    @Override
    public BlockGrid blocks(int margin) {
        return blockGrids.computeIfAbsent(margin, m -> new BlockGrid(volume, m));
    }

    @Override
    public double maxGradient(ValueRange range) {
        return GradientVolume.maxMagnitude(volume, range, TaskProgress.NONE);
    }

    /** {@return the bytes of texture memory held} */
    @Override
    public long byteSize() {
        return texture.byteSize();
    }

    @Override
    public void dispose(GL3ES3 gl) {
        texture.dispose(gl);
    }
}
