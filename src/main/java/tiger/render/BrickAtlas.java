package tiger.render;

import com.jogamp.opengl.GL3ES3;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import tiger.core.GLResource;
import tiger.core.Texture3D;
import tiger.core.Uniforms;
import tiger.volume.brick.BrickLayout;

/**
 * The cache texture of a bricked volume: one 3D texture of slots, each a brick's payload with its apron ({@link
 * BrickLayout#slotSize}), laid out x fastest, then y, then z, in the format and encoding of the volume's type
 * ({@link TexelEncoding}), so a filtered read inside a slot is the one-texture read of those voxels. Its size is
 * fixed when made: as many slots as asked for, within {@code GL_MAX_3D_TEXTURE_SIZE} and {@link
 * #MAX_SLOTS_PER_AXIS} per axis.
 */
final class BrickAtlas implements GLResource {
    /** The most slots along an axis: an entry packs each position in 10 bits. */
    static final int MAX_SLOTS_PER_AXIS = 1023;

    private final BrickLayout layout;
    private TexelEncoding encoding;
    private int[] slots; // along each axis
    private final Texture3D texture = new Texture3D("brickAtlas");
    private ByteBuffer converted; // one slot's texels, reused

    /** An atlas of {@code layout}'s slots; {@link #allocate} makes its texture. */
    BrickAtlas(BrickLayout layout) {
        this.layout = layout;
    }

    /**
     * The slots along each axis for {@code wanted} slots of {@code layout} within {@code maxSize} texels an axis:
     * filling x, then y, then z, then trimming y and x to the fewest that still hold them; null when they cannot fit.
     */
    static int[] arrangement(BrickLayout layout, long wanted, int maxSize) {
        int[] most = new int[3];
        for (int a = 0; a < 3; a++) most[a] = Math.min(MAX_SLOTS_PER_AXIS, maxSize / layout.slotSize(a));
        if (most[0] < 1 || most[1] < 1 || wanted < 1) return null;
        long sx = Math.min(most[0], wanted);
        long sy = Math.min(most[1], ceilDiv(wanted, sx));
        long sz = ceilDiv(wanted, sx * sy);
        if (sz > most[2]) return null;
        sy = ceilDiv(wanted, sx * sz);
        sx = ceilDiv(wanted, sy * sz);
        return new int[] {(int) sx, (int) sy, (int) sz};
    }

    private static long ceilDiv(long a, long b) {
        return (a + b - 1) / b;
    }

    /** {@return the texels the atlas of {@code slots} holds} */
    static long texels(BrickLayout layout, int[] slots) {
        return (long) slots[0] * slots[1] * slots[2] * layout.slotTexels();
    }

    /**
     * Allocates the texture (again: the same texture object, so passes reading it stay valid) for {@code slots}
     * along each axis ({@link #arrangement}) in {@code encoding}, its slots undefined until uploaded.
     */
    void allocate(GL3ES3 gl, TexelEncoding encoding, int[] slots) {
        if (encoding != this.encoding) converted = null;
        this.encoding = encoding;
        this.slots = slots.clone();
        texture.loadData(
                gl,
                slots[0] * layout.slotSize(0),
                slots[1] * layout.slotSize(1),
                slots[2] * layout.slotSize(2),
                encoding.format());
    }

    /** {@return the number of slots, 0 before {@link #allocate}} */
    int capacity() {
        return slots == null ? 0 : slots[0] * slots[1] * slots[2];
    }

    /**
     * Uploads one brick's stored values (little-endian, {@link BrickLayout#boxSize} voxels, x fastest) into {@code
     * slot}, converted to the atlas's texels.
     */
    void upload(GL3ES3 gl, int slot, ByteBuffer stored) {
        int[] size = layout.boxSize(), at = position(slot);
        int[] origin = {at[0] * size[0], at[1] * size[1], at[2] * size[2]};
        ByteBuffer in = stored.duplicate().order(ByteOrder.LITTLE_ENDIAN).rewind();
        if (encoding.isIdentity()) {
            texture.loadBox(gl, origin, size, in);
            return;
        }
        int voxels = (int) layout.slotTexels();
        if (converted == null) {
            converted = ByteBuffer.allocateDirect(voxels * encoding.format().bytesPerTexel())
                    .order(ByteOrder.nativeOrder());
        }
        converted.clear();
        encoding.encode(in, voxels, converted);
        converted.flip();
        texture.loadBox(gl, origin, size, converted);
    }

    /** The slot's position {@code {x, y, z}} among the slots, x fastest. */
    private int[] position(int slot) {
        return new int[] {slot % slots[0], slot / slots[0] % slots[1], slot / (slots[0] * slots[1])};
    }

    /**
     * {@return the page-table entry of {@code slot}: its position packed as {@code x | y << 10 | z << 20}, which the
     * shader unpacks with shifts ({@link #MAX_SLOTS_PER_AXIS})}
     */
    int entry(int slot) {
        int[] at = position(slot);
        return at[0] | at[1] << 10 | at[2] << 20;
    }

    /** Sets the slots' arrangement for the shader. */
    void setUniforms(Uniforms u) {
        u.setFloat("brickPayload", layout.payload(0), layout.payload(1), layout.payload(2))
                .setFloat("slotSize", layout.slotSize(0), layout.slotSize(1), layout.slotSize(2))
                .setFloat("atlasSize", texture.nx(), texture.ny(), texture.nz());
    }

    /** {@return the texture} */
    Texture3D texture() {
        return texture;
    }

    /** {@return how its texels encode the volume's values} */
    TexelEncoding encoding() {
        return encoding;
    }

    @Override
    public void dispose(GL3ES3 gl) {
        texture.dispose(gl);
        slots = null;
    }
}
