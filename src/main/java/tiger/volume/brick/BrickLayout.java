package tiger.volume.brick;

import java.util.Arrays;

/**
 * How a pyramid of levels is cut into bricks: a brick holds {@code P} voxels of payload along each axis (P = {@value
 * #DEFAULT_PAYLOAD} by default) and a one-voxel apron on each side, so its slot is {@code P + 2} texels an axis and
 * brick {@code b} of a level is the source box with origin {@code b·P − 1} and size {@code P + 2} along each axis
 * (clamped to the edge outside the grid, as {@link BrickSource#read} does). With voxel coordinate {@code u = p·n −
 * ½}, a trilinear read at {@code u} in {@code [b·P − ½, (b+1)·P − ½)} touches voxels {@code b·P − 1} to {@code
 * (b+1)·P}, all inside brick {@code b}'s slot, so reads inside bricks equal the whole grid's across brick faces.
 * <p>
 * An axis of level 0 shorter than {@code P} is one brick of its own length along that axis at every level (levels
 * only shrink): a 3072×2614×1 image is bricks of 62×62×1 voxels in slots of 64×64×3 texels, not of 64³. Along the
 * other axes the layout is exactly the one above. GL-free and immutable.
 */
public final class BrickLayout {
    /** The default payload {@code P}: with the apron a slot is 64 texels an axis. */
    public static final int DEFAULT_PAYLOAD = 62;
    /** Voxels of apron on each side of a brick's payload. */
    public static final int APRON = 1;

    private final int[][] dims; // per level {nx, ny, nz}
    private final int[] payload; // per axis

    /**
     * The layout of {@code source}'s levels in bricks of {@code payload} voxels an axis.
     *
     * @param source the levels
     * @param payload {@code P}, at least 1
     * @return the layout
     */
    public static BrickLayout of(BrickSource source, int payload) {
        int[][] dims = new int[source.levelCount()][];
        for (int l = 0; l < dims.length; l++) dims[l] = source.dimensions(l).clone();
        return new BrickLayout(dims, payload);
    }

    /**
     * The layout of levels of the given grid sizes in bricks of {@code payload} voxels an axis.
     *
     * @param dims each level's {@code {nx, ny, nz}}, level 0 first, each at least 1
     * @param payload {@code P}, at least 1
     * @throws IllegalArgumentException when there is no level, a size is not positive or {@code payload < 1}
     */
    public BrickLayout(int[][] dims, int payload) {
        if (payload < 1) throw new IllegalArgumentException("brick payload must be at least 1, got " + payload);
        if (dims.length == 0) throw new IllegalArgumentException("a bricked volume needs at least one level");
        this.dims = new int[dims.length][];
        for (int l = 0; l < dims.length; l++) {
            if (dims[l].length != 3 || Arrays.stream(dims[l]).anyMatch(n -> n < 1)) {
                throw new IllegalArgumentException("level " + l + " has no valid size: " + Arrays.toString(dims[l]));
            }
            this.dims[l] = dims[l].clone();
        }
        this.payload = new int[3];
        for (int a = 0; a < 3; a++) this.payload[a] = Math.min(payload, dims[0][a]);
    }

    /** {@return the number of levels} */
    public int levelCount() {
        return dims.length;
    }

    /**
     * {@return a level's grid size {@code {nx, ny, nz}}}
     *
     * @param level the level, 0 the finest
     */
    public int[] dimensions(int level) {
        return dims[level].clone();
    }

    /**
     * {@return the payload voxels of a brick along {@code axis}: {@code P}, or level 0's size where that is smaller}
     *
     * @param axis 0, 1 or 2 for x, y or z
     */
    public int payload(int axis) {
        return payload[axis];
    }

    /**
     * {@return a slot's size in texels along {@code axis}, the payload and the apron on both sides}
     *
     * @param axis 0, 1 or 2 for x, y or z
     */
    public int slotSize(int axis) {
        return payload[axis] + 2 * APRON;
    }

    /** {@return the texels of one slot} */
    public long slotTexels() {
        return (long) slotSize(0) * slotSize(1) * slotSize(2);
    }

    /**
     * {@return a level's bricks along {@code axis}}
     *
     * @param level the level
     * @param axis 0, 1 or 2 for x, y or z
     */
    public int bricks(int level, int axis) {
        return (dims[level][axis] + payload[axis] - 1) / payload[axis];
    }

    /**
     * {@return a level's bricks in all}
     *
     * @param level the level
     */
    public int brickCount(int level) {
        return bricks(level, 0) * bricks(level, 1) * bricks(level, 2);
    }

    /** {@return the bricks of every level together: the pyramid a streamed volume may make resident} */
    public long pyramidBricks() {
        long all = 0;
        for (int l = 0; l < dims.length; l++) all += brickCount(l);
        return all;
    }

    /**
     * {@return the brick of a level holding the voxel coordinate {@code u} (voxel centres at integers) along {@code
     * axis}: {@code floor((u + ½)/P)}, clamped to the level's bricks}
     *
     * @param level the level
     * @param axis 0, 1 or 2 for x, y or z
     * @param u the voxel coordinate
     */
    public int brickAt(int level, int axis, double u) {
        int b = (int) Math.floor((u + 0.5) / payload[axis]);
        return Math.max(0, Math.min(bricks(level, axis) - 1, b));
    }

    /**
     * {@return the source box's first voxel {@code {x, y, z}} of brick {@code key}: {@code b·P − 1}, outside the grid
     * at its low faces}
     *
     * @param key the brick
     * @throws IndexOutOfBoundsException when the key lies outside its level's bricks
     */
    public int[] origin(BrickKey key) {
        int[] b = {key.x(), key.y(), key.z()};
        if (key.level() < 0 || key.level() >= dims.length) {
            throw new IndexOutOfBoundsException("level " + key.level() + " of " + dims.length);
        }
        int[] o = new int[3];
        for (int a = 0; a < 3; a++) {
            if (b[a] < 0 || b[a] >= bricks(key.level(), a)) {
                throw new IndexOutOfBoundsException(key + " lies outside level " + key.level() + "'s bricks");
            }
            o[a] = b[a] * payload[a] - APRON;
        }
        return o;
    }

    /** {@return the source box's size {@code {sx, sy, sz}} of every brick, its slot's size} */
    public int[] boxSize() {
        return new int[] {slotSize(0), slotSize(1), slotSize(2)};
    }

    /**
     * {@return the brick of a level with linear index {@code index}, x fastest}
     *
     * @param level the level
     * @param index from 0 to {@link #brickCount}{@code (level) − 1}
     */
    public BrickKey key(int level, int index) {
        int bx = bricks(level, 0), by = bricks(level, 1);
        return new BrickKey(level, index % bx, (index / bx) % by, index / (bx * by));
    }

    /**
     * {@return the linear index of {@code key} in its level, x fastest}
     *
     * @param key the brick
     */
    public int index(BrickKey key) {
        return key.x() + bricks(key.level(), 0) * (key.y() + bricks(key.level(), 1) * key.z());
    }
}
