package tiger.render;

import com.jogamp.opengl.GL3ES3;
import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import tiger.core.Pass;
import tiger.core.Texture3D;
import tiger.core.TextureFormat;
import tiger.core.Uniforms;
import tiger.math.Mat4;
import tiger.math.Vec3;
import tiger.volume.GradientVolume;
import tiger.volume.StoredRange;
import tiger.volume.TaskProgress;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.brick.BrickFeed;
import tiger.volume.brick.BrickKey;
import tiger.volume.brick.BrickLayout;
import tiger.volume.brick.BrickSource;
import tiger.volume.brick.SynchronousBrickFeed;
import tiger.volume.brick.VolumeBrickSource;

/**
 * A volume the ray caster samples as bricks ({@link BrickLayout}) from a {@link BrickAtlas} through a {@link
 * PageTable}, for volumes larger than {@code GL_MAX_3D_TEXTURE_SIZE} on an axis or than the GPU budget. Two ways to
 * fill it: {@link #upload} makes every brick of one level resident (the finest that fits, or the one asked for);
 * {@link #stream} keeps the coarsest level resident and, before each frame ({@link #prepareFrame}), uploads the
 * bricks the view needs ({@link BrickSelection}) from a {@link BrickFeed} within a byte budget per frame, each
 * sample taking the level its footprint picks ({@link LevelOfDetail}) or the next coarser one resident. At level 0
 * the image is the one-texture image up to the rounding of the atlas's texture coordinates; at a coarser level it
 * is the image of that level's grid. Made from a {@link Volume}, it takes the volume's box, range and blocks; made
 * from a source and its metadata alone (out of core), its blocks are level 0's bricks, bounded by the ranges of the
 * bricks read so far. GL calls on the GL thread.
 */
public final class BrickedVolume implements SampledVolume {
    /** The GPU memory the bricks may take unless told otherwise: 1 GiB. */
    public static final long DEFAULT_GPU_BUDGET_BYTES = 1L << 30;
    /** A streamed atlas that lacks slots grows to this many times the view's bricks, at most to the budget. */
    private static final int GROWTH = 2;
    /** The most levels the shader reads ({@code MAX_LEVELS} of raycast/bricked.glsl). */
    static final int MAX_LEVELS = 16;

    private final Volume volume; // null out of core
    private final BrickSource source;
    private final VolumeBox box;
    private final ValueRange valueRange;
    private final double slope, intercept;
    private final Map<Integer, BlockGrid> blockGrids = new HashMap<>(); // by margin, until a brick's range is known
    private final float[] brickMin, brickMax; // level 0's, out of core only: ±∞ until read
    private final BrickLayout layout;
    private final long budget;
    private final PageTable pages;
    private final BrickAtlas atlas;
    private int finest = -1, coarsest = -1; // the levels the shader may sample
    private double levelBias = LevelOfDetail.FULL_DETAIL;
    // streaming only
    private BrickFeed feed;
    private BrickResidency residency;
    private long frameBytes;
    private int pending;
    private int streamSlots; // the most the budget holds
    private TextureFormat streamFormat; // that atlas's, kept as it grows
    private Selection selectedFor; // what the bricks selected were selected for
    private List<BrickKey> selected;

    /** What a selection depends on besides the layout and the atlas: the eye in the box's frame and the footprint. */
    private record Selection(Vec3 eye, LevelOfDetail lod) {}

    /**
     * Bricks of {@code payload} voxels an axis for {@code volume}, its coarser levels halved in memory ({@link
     * VolumeBrickSource}), within {@code gpuBudgetBytes} of texture memory; {@link #upload} or {@link #stream} sends
     * them.
     * @param volume the volume
     * @param payload the bricks' payload {@code P} ({@link BrickLayout#DEFAULT_PAYLOAD})
     * @param gpuBudgetBytes the texture memory the bricks may take
     */
    public BrickedVolume(Volume volume, int payload, long gpuBudgetBytes) {
        this(volume, new VolumeBrickSource(volume, payload, volume.toString()), payload, gpuBudgetBytes);
    }

    /**
     * Bricks of {@code payload} voxels an axis read from {@code source}, whose level 0 holds {@code volume}'s
     * stored values (a store's pyramid, say), within {@code gpuBudgetBytes} of texture memory; {@link #upload} or
     * {@link #stream} sends them.
     * @param volume the volume at full resolution, for its box, value range and occupancy
     * @param source the levels the bricks are read from
     * @param payload the bricks' payload {@code P} ({@link BrickLayout#DEFAULT_PAYLOAD})
     * @param gpuBudgetBytes the texture memory the bricks may take
     * @throws IllegalArgumentException when the source's level 0 is not the volume's grid and type, or it has more
     *     levels than the shader reads
     */
    public BrickedVolume(Volume volume, BrickSource source, int payload, long gpuBudgetBytes) {
        this(
                volume,
                sourceOf(volume, source),
                VolumeBox.of(volume),
                ValueRange.of(volume),
                volume.slope(),
                volume.intercept(),
                payload,
                gpuBudgetBytes);
    }

    /** {@code source}, checked to hold {@code volume}'s grid and type at level 0. */
    private static BrickSource sourceOf(Volume volume, BrickSource source) {
        int[] n = {volume.nx(), volume.ny(), volume.nz()};
        if (!Arrays.equals(source.dimensions(0), n) || source.type() != volume.type()) {
            throw new IllegalArgumentException(source.location() + ": level 0 is "
                    + Arrays.toString(source.dimensions(0)) + " voxels of "
                    + source.type().label() + ", not "
                    + volume + "'s " + Arrays.toString(n) + " of "
                    + volume.type().label());
        }
        return source;
    }

    /**
     * Bricks of {@code payload} voxels an axis read from {@code source} with no volume in memory, within {@code
     * gpuBudgetBytes} of texture memory; {@link #upload} or {@link #stream} sends them. Empty-space skipping takes
     * its blocks from the ranges of the level-0 bricks read so far ({@link BlockGrid#BlockGrid(BrickLayout, float[],
     * float[], int, double, double)}); a 2D transfer function is refused, as its gradient axis needs the largest
     * gradient over every voxel.
     * @param source the levels the bricks are read from
     * @param box the box of the source's level-0 grid (its spacing, and its affine where it has one)
     * @param slope the rescale from stored to physical values, {@code slope·s + intercept} (1 for none)
     * @param intercept the rescale's intercept (0 for none)
     * @param valueRange the range of the physical values (from the store's metadata or as the user gives it): the
     *     default normalization, which an in-core render of the same data given the same range reproduces; not
     *     trusted to bound the values ({@link #valueBounds} comes from the bricks read)
     * @param payload the bricks' payload {@code P} ({@link BrickLayout#DEFAULT_PAYLOAD})
     * @param gpuBudgetBytes the texture memory the bricks may take
     * @throws IllegalArgumentException when the slope is 0 or not finite, or the source has more levels than the
     *     shader reads
     */
    public BrickedVolume(
            BrickSource source,
            VolumeBox box,
            double slope,
            double intercept,
            ValueRange valueRange,
            int payload,
            long gpuBudgetBytes) {
        this(null, source, box, valueRange, rescaleSlope(source, slope), intercept, payload, gpuBudgetBytes);
    }

    private static double rescaleSlope(BrickSource source, double slope) {
        if (slope == 0 || !Double.isFinite(slope)) {
            throw new IllegalArgumentException(source.location() + ": the rescale slope " + slope
                    + " maps no stored value to a distinct physical one");
        }
        return slope;
    }

    private BrickedVolume(
            Volume volume,
            BrickSource source,
            VolumeBox box,
            ValueRange valueRange,
            double slope,
            double intercept,
            int payload,
            long gpuBudgetBytes) {
        if (source.levelCount() > MAX_LEVELS) {
            throw new IllegalArgumentException(source.location() + " has " + source.levelCount()
                    + " levels of bricks of " + payload + ", more than the " + MAX_LEVELS
                    + " a shader reads: use larger bricks");
        }
        this.volume = volume;
        this.source = source;
        this.box = box;
        this.valueRange = valueRange;
        this.slope = slope;
        this.intercept = intercept;
        layout = BrickLayout.of(source, payload);
        budget = gpuBudgetBytes;
        pages = new PageTable(layout);
        atlas = new BrickAtlas(layout);
        int level0 = volume == null ? layout.brickCount(0) : 0;
        brickMin = new float[level0];
        brickMax = new float[level0];
        Arrays.fill(brickMin, Float.NEGATIVE_INFINITY);
        Arrays.fill(brickMax, Float.POSITIVE_INFINITY);
    }

    /**
     * {@return the finest level all of whose bricks fit {@code budget} bytes and {@code maxSize} texels an axis, in
     * the format {@link VolumeTexture#defaultFormat} picks for the atlas; -1 when not even the coarsest does}
     * @param layout the layout
     * @param type the stored type
     * @param budget the texture memory the atlas may take
     * @param maxSize {@code GL_MAX_3D_TEXTURE_SIZE}
     */
    static int finestLevelThatFits(BrickLayout layout, VoxelType type, long budget, int maxSize) {
        for (int l = 0; l < layout.levelCount(); l++) {
            if (bytesFor(layout, type, layout.brickCount(l), maxSize) <= budget) return l;
        }
        return -1;
    }

    /** The bytes an atlas of {@code count} slots takes, or MAX_VALUE when one texture cannot hold them. */
    private static long bytesFor(BrickLayout layout, VoxelType type, long count, int maxSize) {
        int[] slots = BrickAtlas.arrangement(layout, count, maxSize);
        if (slots == null) return Long.MAX_VALUE;
        long texels = BrickAtlas.texels(layout, slots);
        return texels * VolumeTexture.defaultFormat(type, texels).bytesPerTexel();
    }

    /**
     * Sends every brick of the finest level that fits; call on the GL thread.
     * @param gl the context's GL, current on this thread
     * @throws IllegalArgumentException when not even the coarsest level fits the budget
     */
    public void upload(GL3ES3 gl) {
        int l = finestLevelThatFits(layout, source.type(), budget, Texture3D.maxSize(gl));
        if (l < 0) throw tooSmall();
        upload(gl, l);
    }

    private IllegalArgumentException tooSmall() {
        long slot = layout.slotTexels()
                * VolumeTexture.defaultFormat(source.type(), 1).bytesPerTexel();
        int last = layout.levelCount() - 1;
        return new IllegalArgumentException(source.location() + " does not fit the GPU budget of " + mib(budget)
                + " even as bricks: its coarsest level needs " + layout.brickCount(last) + " bricks of " + mib(slot)
                + " each; raise the GPU budget (--gpu-budget MIB)");
    }

    private static String mib(long bytes) {
        return String.format(Locale.ROOT, "%.1f MiB", bytes / 1048576.0);
    }

    /**
     * Sends every brick of {@code level} (and frees what a previous upload held); call on the GL thread.
     * @param gl the context's GL, current on this thread
     * @param level the level, 0 the finest
     */
    public void upload(GL3ES3 gl, int level) {
        int count = layout.brickCount(level);
        allocate(gl, count);
        SynchronousBrickFeed all = new SynchronousBrickFeed(source, layout);
        for (int i = 0; i < count; i++) {
            BrickKey key = layout.key(level, i);
            atlas.upload(gl, i, noteRange(key, read(all, key)));
            pages.set(key, atlas.entry(i));
        }
        pages.upload(gl);
        finest = coarsest = level;
        feed = null;
        residency = null;
    }

    /**
     * Streams from now on: the coarsest level uploaded now and kept, and before each frame the bricks the view needs,
     * nearest first, taken from {@code feed} as far as {@code frameBytes} of uploads allow. The atlas holds the
     * coarsest level at first and grows, when a view needs more, to {@value #GROWTH} times that view's bricks, at
     * most as many slots as the budget holds (at most every brick of every level).
     * @param gl the context's GL, current on this thread
     * @param feed where brick data comes from; it must not block
     * @param frameBytes the bytes of brick data one frame may upload (at least one brick goes each frame)
     * @param bias the level-of-detail bias ({@link LevelOfDetail}); negative infinity keeps level 0 everywhere
     * @throws IllegalArgumentException when the budget cannot hold the coarsest level
     */
    public void stream(GL3ES3 gl, BrickFeed feed, long frameBytes, double bias) {
        int maxSize = Texture3D.maxSize(gl);
        int last = layout.levelCount() - 1;
        long all = 0;
        for (int l = 0; l <= last; l++) all += layout.brickCount(l);
        long count = all;
        while (count > layout.brickCount(last) && bytesFor(layout, source.type(), count, maxSize) > budget) {
            count = Math.max(layout.brickCount(last), count * 7 / 8);
        }
        if (bytesFor(layout, source.type(), count, maxSize) > budget) throw tooSmall();
        streamSlots = (int) count;
        int[] most = BrickAtlas.arrangement(layout, count, maxSize);
        streamFormat = VolumeTexture.defaultFormat(source.type(), BrickAtlas.texels(layout, most));
        allocateStreaming(gl, layout.brickCount(last));
        this.feed = feed;
        this.frameBytes = frameBytes;
        selectedFor = null;
        levelBias = bias;
        finest = 0;
        coarsest = last;
    }

    /**
     * An atlas of at least {@code count} slots in the streaming format, holding the coarsest level only: what a
     * previous atlas held is gone, and the bricks the next frames need are asked for again. The texture starts small
     * and grows ({@link #prepareFrame}), since allocating one costs time in proportion to its size where GPU memory
     * is host memory (llvmpipe zeroes it: about 3 ms per MiB on the development machine, 3 s for 1 GiB).
     */
    private void allocateStreaming(GL3ES3 gl, int count) {
        int last = layout.levelCount() - 1;
        allocate(gl, count, streamFormat);
        residency = new BrickResidency(atlas.capacity(), last);
        residency.beginFrame(List.of());
        SynchronousBrickFeed now = new SynchronousBrickFeed(source, layout);
        for (int i = 0; i < layout.brickCount(last); i++) {
            BrickKey key = layout.key(last, i);
            int slot = residency.place(key).slot();
            atlas.upload(gl, slot, noteRange(key, read(now, key)));
            pages.set(key, atlas.entry(slot));
        }
        pages.upload(gl);
    }

    private void allocate(GL3ES3 gl, int count) {
        int[] slots = arrangement(gl, count);
        allocate(gl, count, VolumeTexture.defaultFormat(source.type(), BrickAtlas.texels(layout, slots)));
    }

    private void allocate(GL3ES3 gl, int count, TextureFormat format) {
        pages.clear();
        atlas.allocate(
                gl, new TexelEncoding(source.type(), slope, intercept, valueRange, format), arrangement(gl, count));
    }

    private int[] arrangement(GL3ES3 gl, int count) {
        int[] slots = BrickAtlas.arrangement(layout, count, Texture3D.maxSize(gl));
        if (slots == null) {
            throw new IllegalArgumentException(
                    source.location() + ": " + count + " bricks are more than one 3D texture holds");
        }
        return slots;
    }

    /**
     * Out of core, keeps the range of a level-0 brick's stored values for skipping; a new range makes the next
     * {@link #blocks} a new grid. {@return the data}
     */
    private ByteBuffer noteRange(BrickKey key, ByteBuffer data) {
        if (volume != null || key.level() != 0) return data;
        int i = layout.index(key);
        if (brickMin[i] == Float.NEGATIVE_INFINITY) {
            StoredRange r;
            try {
                r = StoredRange.scan(data, source.type(), 0, layout.slotTexels());
            } catch (IllegalArgumentException e) { // a NaN or infinite voxel, which no range bounds
                throw new IllegalArgumentException(source.location() + ", brick " + key + ": " + e.getMessage(), e);
            }
            float lo = (float) r.lo(), hi = (float) r.hi(); // rounded outwards, so that they still bound float64 data
            brickMin[i] = lo > r.lo() ? Math.nextDown(lo) : lo;
            brickMax[i] = hi < r.hi() ? Math.nextUp(hi) : hi;
            blockGrids.clear();
        }
        return data;
    }

    private static ByteBuffer read(BrickFeed feed, BrickKey key) {
        try {
            return feed.poll(key);
        } catch (VolumeException e) {
            throw new IllegalStateException(e.getMessage(), e);
        }
    }

    /**
     * Streaming: selects the bricks {@code s}'s view needs and uploads those at hand, within the frame's bytes. The
     * bands of one frame, and frames of an unchanged view, share one selection: it depends only on the eye, the
     * footprint and the atlas, and takes milliseconds for a large pyramid.
     */
    @Override
    public void prepareFrame(GL3ES3 gl, RenderSettings s, Mat4 model) {
        if (feed == null) return;
        VolumeBox box = box();
        Selection view = new Selection(
                box.vectorToBox(model.inverse().transformPoint(s.camera().eye())),
                LevelOfDetail.of(s.camera(), s.height(), levelBias));
        if (!view.equals(selectedFor)) {
            selected =
                    BrickSelection.of(layout, box.halfSize(), view.eye(), box.referenceStep(), view.lod(), streamSlots);
            selectedFor = view;
        }
        if (selected.size() > residency.capacity()) {
            allocateStreaming(gl, (int) Math.min(streamSlots, (long) GROWTH * selected.size()));
        }
        List<BrickKey> needed = selected;
        residency.beginFrame(needed);
        List<BrickKey> missing = new ArrayList<>();
        for (BrickKey key : needed) {
            if (!residency.isResident(key)) missing.add(key);
        }
        feed.want(missing);
        long sent = 0,
                slotBytes = layout.slotTexels() * atlas.encoding().format().bytesPerTexel();
        pending = 0;
        for (BrickKey key : missing) {
            ByteBuffer data = sent < frameBytes || sent == 0 ? read(feed, key) : null;
            if (data == null) {
                pending++;
                continue;
            }
            BrickResidency.Placement p = residency.place(key);
            if (p.evicted() != null) pages.set(p.evicted(), PageTable.NOT_RESIDENT);
            atlas.upload(gl, p.slot(), noteRange(key, data));
            pages.set(key, atlas.entry(p.slot()));
            sent += slotBytes;
        }
        pages.upload(gl);
    }

    /** {@return the bricks the last streamed frame needed but did not have: 0 once its image is the exact one} */
    public int pending() {
        return pending;
    }

    /** {@return the bricks resident now} */
    public int residentCount() {
        return residency != null ? residency.residentCount() : finest < 0 ? 0 : layout.brickCount(finest);
    }

    /** {@return the atlas's slots: the bricks the GPU budget holds at once} */
    public int slots() {
        return atlas.capacity();
    }

    /** {@return the finest level the shader samples, -1 before an upload} */
    @Override
    public int level() {
        return finest;
    }

    /** {@return the brick layout of the levels} */
    public BrickLayout layout() {
        return layout;
    }

    /** {@return the levels the bricks are read from} */
    public BrickSource source() {
        return source;
    }

    @Override
    public int[] dimensions() {
        return source.dimensions(0);
    }

    @Override
    public VolumeBox box() {
        return box;
    }

    @Override
    public ValueRange valueRange() {
        return valueRange;
    }

    /** In core the volume's range; out of core the union of level 0's brick ranges, once every brick was read. */
    @Override
    public Optional<ValueRange> valueBounds() {
        if (volume != null) return Optional.of(ValueRange.of(volume));
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < brickMin.length; i++) {
            if (brickMin[i] == Float.NEGATIVE_INFINITY) return Optional.empty();
            lo = Math.min(lo, brickMin[i]);
            hi = Math.max(hi, brickMax[i]);
        }
        double a = slope * lo + intercept, b = slope * hi + intercept;
        return Optional.of(new ValueRange(Math.min(a, b), Math.max(a, b)));
    }

    @Override
    public BlockGrid blocks(int margin) {
        return blockGrids.computeIfAbsent(
                margin,
                m -> volume != null
                        ? new BlockGrid(volume, m)
                        : new BlockGrid(layout, brickMin, brickMax, m, slope, intercept));
    }

    @Override
    public double maxGradient(ValueRange range) {
        if (volume == null) {
            throw new IllegalArgumentException("a 2D transfer function scales gradients by their largest magnitude over"
                    + " every voxel, which " + source.location() + " streamed out of core does not give:"
                    + " use a 1D transfer function (--tf)");
        }
        return GradientVolume.maxMagnitude(volume, range, TaskProgress.NONE);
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
        if (atlas.capacity() == 0)
            throw new IllegalStateException("the bricked volume of " + source.location() + " was not uploaded");
    }

    @Override
    public void setUniforms(Uniforms u) {
        atlas.setUniforms(u);
        pages.setUniforms(u);
        u.setInt("finestLevel", finest).setInt("coarsestLevel", coarsest).setFloat("levelBias", (float)
                Math.max(levelBias, -1e30));
    }

    /** A coarser level's read at {@code u_L = (u + ½)/2^L − ½} reaches {@code 3·2^L} voxels of the full grid past u. */
    @Override
    public int readReach() {
        return coarsest <= 0 ? 0 : (3 << coarsest) - 1;
    }

    @Override
    public long byteSize() {
        return atlas.texture().byteSize() + pages.texture().byteSize();
    }

    @Override
    public void dispose(GL3ES3 gl) {
        atlas.dispose(gl);
        pages.dispose(gl);
        finest = coarsest = -1;
        feed = null;
        residency = null;
    }
}
