package tiger.render;

import com.jogamp.opengl.GL3ES3;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import tiger.core.Pass;
import tiger.core.Texture3D;
import tiger.core.TextureFormat;
import tiger.core.Uniforms;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.brick.BrickKey;
import tiger.volume.brick.BrickLayout;
import tiger.volume.brick.VolumeBrickSource;

/**
 * A volume the ray caster samples as bricks ({@link BrickLayout}) from a {@link BrickAtlas} through a {@link
 * PageTable}, for volumes larger than {@code GL_MAX_3D_TEXTURE_SIZE} on an axis or than the GPU budget: the levels
 * of a {@link VolumeBrickSource}, every brick of one level resident, the finest level whose bricks fit the budget
 * and the texture size limit. At level 0 the image is the one-texture image up to the rounding of the atlas's
 * texture coordinates; at a coarser level it is the image of that level's grid. GL calls on the GL thread.
 */
public final class BrickedVolume implements SampledVolume {
    /** The GPU memory the bricks may take unless told otherwise: 1 GiB. */
    public static final long DEFAULT_GPU_BUDGET_BYTES = 1L << 30;
    /** The most levels the shader reads ({@code MAX_LEVELS} of raycast/bricked.glsl). */
    static final int MAX_LEVELS = 16;

    private final Volume volume;
    private final VolumeBrickSource source;
    private final BrickLayout layout;
    private final long budget;
    private BrickAtlas atlas;
    private final PageTable pages;
    private int level = -1; // the resident level

    /**
     * Bricks of {@code payload} voxels an axis for {@code volume}, within {@code gpuBudgetBytes} of texture memory;
     * {@link #upload} sends them.
     * @param volume the volume
     * @param payload the bricks' payload {@code P} ({@link BrickLayout#DEFAULT_PAYLOAD})
     * @param gpuBudgetBytes the texture memory the bricks may take
     */
    public BrickedVolume(Volume volume, int payload, long gpuBudgetBytes) {
        this.volume = volume;
        source = new VolumeBrickSource(volume, payload, volume.toString());
        if (source.levelCount() > MAX_LEVELS) {
            throw new IllegalArgumentException(volume + " needs " + source.levelCount() + " levels of bricks of "
                    + payload + ", more than the " + MAX_LEVELS + " a shader reads: use larger bricks");
        }
        layout = BrickLayout.of(source, payload);
        budget = gpuBudgetBytes;
        pages = new PageTable(layout);
    }

    /**
     * {@return the finest level all of whose bricks fit {@code budget} bytes and {@code maxSize} texels an axis, in
     * the format {@link VolumeTexture#defaultFormat} picks for the atlas; -1 when not even the coarsest does}
     * @param layout the layout
     * @param type the stored type
     * @param budget the texture memory the atlas may take
     * @param maxSize {@code GL_MAX_3D_TEXTURE_SIZE}
     */
    static int finestLevelThatFits(BrickLayout layout, tiger.volume.VoxelType type, long budget, int maxSize) {
        for (int l = 0; l < layout.levelCount(); l++) {
            int[] slots = BrickAtlas.arrangement(layout, layout.brickCount(l), maxSize);
            if (slots == null) continue;
            long texels = BrickAtlas.texels(layout, slots);
            if (texels * VolumeTexture.defaultFormat(type, texels).bytesPerTexel() <= budget) return l;
        }
        return -1;
    }

    /**
     * Sends every brick of the finest level that fits; call on the GL thread.
     * @param gl the context's GL, current on this thread
     * @throws IllegalArgumentException when not even the coarsest level fits the budget
     */
    public void upload(GL3ES3 gl) {
        int l = finestLevelThatFits(layout, volume.type(), budget, Texture3D.maxSize(gl));
        if (l < 0) {
            long slot = layout.slotTexels()
                    * VolumeTexture.defaultFormat(volume.type(), 1).bytesPerTexel();
            int coarsest = layout.levelCount() - 1;
            throw new IllegalArgumentException(volume + " does not fit the GPU budget of " + mib(budget)
                    + " even as bricks: its coarsest level needs " + layout.brickCount(coarsest) + " bricks of "
                    + mib(slot) + " each; raise the GPU budget (--gpu-budget MIB)");
        }
        upload(gl, l);
    }

    private static String mib(long bytes) {
        return String.format(java.util.Locale.ROOT, "%.1f MiB", bytes / 1048576.0);
    }

    /**
     * Sends every brick of {@code level} (and frees what a previous upload held); call on the GL thread.
     * @param gl the context's GL, current on this thread
     * @param level the level, 0 the finest
     */
    public void upload(GL3ES3 gl, int level) {
        int count = layout.brickCount(level);
        int[] slots = BrickAtlas.arrangement(layout, count, Texture3D.maxSize(gl));
        if (slots == null) {
            throw new IllegalArgumentException(
                    "level " + level + " of " + volume + " has more bricks (" + count + ") than one 3D texture holds");
        }
        TextureFormat format = VolumeTexture.defaultFormat(volume.type(), BrickAtlas.texels(layout, slots));
        if (atlas != null) atlas.dispose(gl);
        pages.clear();
        atlas = new BrickAtlas(layout, new TexelEncoding(volume, format), slots);
        atlas.allocate(gl);
        int[] size = layout.boxSize();
        ByteBuffer box = ByteBuffer.allocateDirect(
                        Math.toIntExact(layout.slotTexels() * volume.type().bytes()))
                .order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < count; i++) {
            BrickKey key = layout.key(level, i);
            box.clear();
            source.read(level, layout.origin(key), size, box);
            atlas.upload(gl, i, box);
            pages.set(key, i);
        }
        pages.upload(gl);
        this.level = level;
    }

    /** {@return the level whose bricks are resident, -1 before an upload} */
    @Override
    public int level() {
        return level;
    }

    /** {@return the brick layout of the levels} */
    public BrickLayout layout() {
        return layout;
    }

    /** {@return the levels the bricks are read from} */
    public VolumeBrickSource source() {
        return source;
    }

    @Override
    public Volume volume() {
        return volume;
    }

    @Override
    public float[] valueMapping(ValueRange range) {
        requireUploaded();
        return atlas.encoding().valueMapping(range);
    }

    @Override
    public boolean bricked() {
        return true;
    }

    @Override
    public void bindTo(Pass pass) {
        requireUploaded();
        pass.input("brickAtlas", atlas.texture()).input("pageTable", pages.texture());
    }

    private void requireUploaded() {
        if (atlas == null) throw new IllegalStateException("the bricked volume " + volume + " was not uploaded");
    }

    @Override
    public void setUniforms(Uniforms u) {
        atlas.setUniforms(u);
        pages.setUniforms(u);
        u.setInt("finestLevel", level).setInt("coarsestLevel", level);
    }

    /** A coarser level's read at {@code u_L = (u + ½)/2^L − ½} reaches {@code 3·2^L} voxels of the full grid past u. */
    @Override
    public int readReach() {
        return level <= 0 ? 0 : (3 << level) - 1;
    }

    @Override
    public long byteSize() {
        return (atlas == null ? 0 : atlas.texture().byteSize())
                + pages.texture().byteSize();
    }

    @Override
    public void dispose(GL3ES3 gl) {
        if (atlas != null) atlas.dispose(gl);
        atlas = null;
        pages.dispose(gl);
        level = -1;
    }
}
