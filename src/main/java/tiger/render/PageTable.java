package tiger.render;

import com.jogamp.opengl.GL3ES3;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.IntBuffer;
import java.util.Arrays;
import tiger.core.GLResource;
import tiger.core.Texture3D;
import tiger.core.TextureFormat;
import tiger.core.Uniforms;
import tiger.volume.brick.BrickKey;
import tiger.volume.brick.BrickLayout;

/**
 * Where each brick of every level lives in a {@link BrickAtlas}: one integer 3D texture (R32I, read with {@code
 * texelFetch}) holding each level's brick grid, stacked along z from the level's offset, a texel the brick's slot or
 * {@value #NOT_RESIDENT}. Edited on the host; {@link #upload} sends what changed.
 */
final class PageTable implements GLResource {
    /** The entry of a brick that is not resident. */
    static final int NOT_RESIDENT = -1;

    private final BrickLayout layout;
    private final int[] offsets; // each level's first z
    private final int width, height, depth;
    private final int[] entries;
    private final Texture3D texture = new Texture3D("pageTable");
    private boolean dirty = true;

    PageTable(BrickLayout layout) {
        this.layout = layout;
        offsets = new int[layout.levelCount()];
        int w = 0, h = 0, d = 0;
        for (int l = 0; l < layout.levelCount(); l++) {
            offsets[l] = d;
            w = Math.max(w, layout.bricks(l, 0));
            h = Math.max(h, layout.bricks(l, 1));
            d += layout.bricks(l, 2);
        }
        width = w;
        height = h;
        depth = d;
        entries = new int[Math.multiplyExact(Math.multiplyExact(w, h), d)];
        Arrays.fill(entries, NOT_RESIDENT);
    }

    /** Marks every brick absent. */
    void clear() {
        Arrays.fill(entries, NOT_RESIDENT);
        dirty = true;
    }

    /** Points {@code key} at {@code slot}, or with {@link #NOT_RESIDENT} marks it absent. */
    void set(BrickKey key, int slot) {
        entries[at(key)] = slot;
        dirty = true;
    }

    /** {@return the slot of {@code key}, or {@link #NOT_RESIDENT}} */
    int slot(BrickKey key) {
        return entries[at(key)];
    }

    private int at(BrickKey key) {
        return key.x() + width * (key.y() + height * (key.z() + offsets[key.level()]));
    }

    /** Sends the table to its texture when it changed since the last upload (a few bytes a brick). */
    void upload(GL3ES3 gl) {
        if (!dirty) return;
        IntBuffer texels = ByteBuffer.allocateDirect(Integer.BYTES * entries.length)
                .order(ByteOrder.nativeOrder())
                .asIntBuffer()
                .put(entries)
                .flip();
        if (texture.id() == 0) {
            texture.loadData(gl, width, height, depth, TextureFormat.R32I, texels);
            texture.setNearestFilter(gl); // an integer texture with linear filtering is incomplete
        } else {
            texture.loadSlices(gl, 0, depth, texels);
        }
        dirty = false;
    }

    /** Sets each level's grid, bricks and offset into the table. */
    void setUniforms(Uniforms u) {
        for (int l = 0; l < layout.levelCount(); l++) {
            int[] n = layout.dimensions(l);
            u.setFloat("levelSize[" + l + "]", n[0], n[1], n[2])
                    .setInt("levelBricks[" + l + "]", layout.bricks(l, 0), layout.bricks(l, 1), layout.bricks(l, 2))
                    .setInt("pageOffset[" + l + "]", offsets[l]);
        }
    }

    /** {@return the texture} */
    Texture3D texture() {
        return texture;
    }

    @Override
    public void dispose(GL3ES3 gl) {
        texture.dispose(gl);
        dirty = true;
    }
}
