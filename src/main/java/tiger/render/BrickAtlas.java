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
 * fixed when made: as many slots as asked for, within {@code GL_MAX_3D_TEXTURE_SIZE} per axis.
 */
final class BrickAtlas implements GLResource {
    private final BrickLayout layout;
    private final TexelEncoding encoding;
    private final int[] slots; // along each axis
    private final Texture3D texture = new Texture3D("brickAtlas");
    private ByteBuffer converted; // one slot's texels, reused

    /** An atlas of at least {@code capacity} slots arranged as {@link #arrangement} says; {@link #allocate} makes it. */
    BrickAtlas(BrickLayout layout, TexelEncoding encoding, int[] slots) {
        this.layout = layout;
        this.encoding = encoding;
        this.slots = slots.clone();
    }

    /**
     * The slots along each axis for {@code wanted} slots of {@code layout} within {@code maxSize} texels an axis:
     * filling x, then y, then z, then trimming y and x to the fewest that still hold them; null when they cannot fit.
     */
    static int[] arrangement(BrickLayout layout, long wanted, int maxSize) {
        int[] most = new int[3];
        for (int a = 0; a < 3; a++) most[a] = maxSize / layout.slotSize(a);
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

    /** Allocates the texture, its slots undefined until uploaded. */
    void allocate(GL3ES3 gl) {
        texture.loadData(
                gl,
                slots[0] * layout.slotSize(0),
                slots[1] * layout.slotSize(1),
                slots[2] * layout.slotSize(2),
                encoding.format());
    }

    /** {@return the number of slots} */
    int capacity() {
        return slots[0] * slots[1] * slots[2];
    }

    /**
     * Uploads one brick's stored values (little-endian, {@link BrickLayout#boxSize} voxels, x fastest) into {@code
     * slot}, converted to the atlas's texels.
     */
    void upload(GL3ES3 gl, int slot, ByteBuffer stored) {
        int[] size = layout.boxSize();
        int[] origin = {
            slot % slots[0] * size[0], slot / slots[0] % slots[1] * size[1], slot / (slots[0] * slots[1]) * size[2]
        };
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

    /** Sets the slots' arrangement for the shader. */
    void setUniforms(Uniforms u) {
        u.setFloat("brickPayload", layout.payload(0), layout.payload(1), layout.payload(2))
                .setFloat("slotSize", layout.slotSize(0), layout.slotSize(1), layout.slotSize(2))
                .setInt("atlasSlots", slots)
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
    }
}
