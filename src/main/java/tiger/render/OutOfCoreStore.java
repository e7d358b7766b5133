package tiger.render;

import java.util.Locale;
import java.util.Optional;
import tiger.volume.StoredRange;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.brick.BrickLayout;
import tiger.volume.brick.CachedBrickFeed;
import tiger.volume.brick.OmeZarrBrickSource;
import tiger.volume.zarr.OmeZarr;
import tiger.volume.zarr.ZarrStore;

/**
 * An OME-Zarr store opened to be rendered out of core, as {@code ./tiger render --stream} and the viewer do: its
 * levels as a brick source, the box of level 0, the value range to normalize by, and the host and GPU budgets. It
 * makes what a render thread streams with, each time anew: the {@link BrickedVolume} (no GL object until {@link
 * BrickedVolume#stream}) and the {@link CachedBrickFeed} that reads its bricks (loader threads until closed). Immutable
 * and thread-safe; it holds no volume and no thread.
 */
public final class OutOfCoreStore {
    /** The host cache's budget unless one is given: 1 GiB. */
    public static final long DEFAULT_HOST_BUDGET_BYTES = 1L << 30;
    /** The brick data one frame uploads: bricks arrive a few a frame, so that a frame never waits long for them. */
    public static final long FRAME_BYTES = 64L << 20;
    /** The host cache's loader threads: enough to overlap a fetch with a decode on a small machine. */
    static final int LOADERS = 2;

    /** Where the value range came from. */
    public enum RangeOrigin {
        /** Given by the caller ({@code --range}). */
        GIVEN("--range"),
        /** The store's {@code omero} window, which {@code ./tiger convert} writes as the data's range. */
        WINDOW("omero window"),
        /** The coarsest level's range, an estimate: a level of means is narrower than the data, whose values clamp. */
        COARSEST_LEVEL("coarsest level (an estimate)");

        private final String label;

        RangeOrigin(String label) {
            this.label = label;
        }

        /** {@return a few words for JSON and messages} */
        public String label() {
            return label;
        }
    }

    private final OmeZarrBrickSource source;
    private final VolumeBox box;
    private final ValueRange range;
    private final RangeOrigin rangeOrigin;
    private final long hostBudget, gpuBudget, brickBytes;

    private OutOfCoreStore(
            OmeZarrBrickSource source,
            ValueRange range,
            RangeOrigin rangeOrigin,
            long hostBudget,
            long gpuBudget,
            long brickBytes) {
        this.source = source;
        int[] n = source.dimensions(0);
        double[] spacing = source.image().level(0).scale();
        this.box = VolumeBox.of(n[0], n[1], n[2], spacing[0], spacing[1], spacing[2]);
        this.range = range;
        this.rangeOrigin = rangeOrigin;
        this.hostBudget = hostBudget;
        this.gpuBudget = gpuBudget;
        this.brickBytes = brickBytes;
    }

    /**
     * Opens {@code store}'s image and its value range: {@code given}, else the store's omero window, else the
     * coarsest level's range (read now, slab by slab).
     * @param store a folder or remote store
     * @param given the range to normalize by, or null for the store's
     * @param hostBudget the bytes the host cache's bricks may take
     * @param gpuBudget the bytes of the GPU atlas
     * @return the store, ready to stream
     * @throws VolumeException naming the store when its metadata is refused or its coarsest level cannot be read
     * @throws IllegalArgumentException when the host budget holds no brick, naming {@code --host-budget}
     */
    public static OutOfCoreStore open(ZarrStore store, ValueRange given, long hostBudget, long gpuBudget)
            throws VolumeException {
        OmeZarrBrickSource source = OmeZarrBrickSource.open(store);
        long brickBytes = BrickLayout.of(source, BrickLayout.DEFAULT_PAYLOAD).slotTexels()
                * source.type().bytes();
        if (hostBudget < brickBytes) {
            throw new IllegalArgumentException(String.format(
                    Locale.ROOT,
                    "%s: a host budget of %.2f MiB holds no brick of %.2f MiB; raise --host-budget MIB",
                    source.location(),
                    hostBudget / 1048576.0,
                    brickBytes / 1048576.0));
        }
        Optional<ValueRange> window = source.image().valueRange();
        if (given != null)
            return new OutOfCoreStore(source, given, RangeOrigin.GIVEN, hostBudget, gpuBudget, brickBytes);
        if (window.isPresent()) {
            return new OutOfCoreStore(source, window.get(), RangeOrigin.WINDOW, hostBudget, gpuBudget, brickBytes);
        }
        StoredRange stored = source.storedRange(source.levelCount() - 1);
        double slope = source.image().slope(), intercept = source.image().intercept();
        double a = slope * stored.lo() + intercept, b = slope * stored.hi() + intercept;
        return new OutOfCoreStore(
                source,
                new ValueRange(Math.min(a, b), Math.max(a, b)),
                RangeOrigin.COARSEST_LEVEL,
                hostBudget,
                gpuBudget,
                brickBytes);
    }

    /** {@return the store's levels as a brick source} */
    public OmeZarrBrickSource source() {
        return source;
    }

    /** {@return the store, for messages: its folder or URL} */
    public String location() {
        return source.location();
    }

    /** {@return the box of level 0's grid, from its shape and scale} */
    public VolumeBox box() {
        return box;
    }

    /** {@return the range of physical values the image is normalized by} */
    public ValueRange valueRange() {
        return range;
    }

    /** {@return where {@link #valueRange} came from} */
    public RangeOrigin rangeOrigin() {
        return rangeOrigin;
    }

    /**
     * {@return for a range from the coarsest level, a sentence saying it is an estimate and what that does; else
     * empty}
     */
    public Optional<String> rangeWarning() {
        if (rangeOrigin != RangeOrigin.COARSEST_LEVEL) return Optional.empty();
        return Optional.of(location() + " states no omero window; the range " + range.lo() + " .. " + range.hi()
                + " is level " + (source.levelCount() - 1) + "'s, narrower than the data's, whose values beyond it"
                + " clamp");
    }

    /** {@return the bytes the host cache's bricks may take} */
    public long hostBudgetBytes() {
        return hostBudget;
    }

    /** {@return the bytes the GPU atlas may take} */
    public long gpuBudgetBytes() {
        return gpuBudget;
    }

    /** {@return the bytes one brick takes in the host cache (its slot's voxels)} */
    public long brickBytes() {
        return brickBytes;
    }

    /**
     * {@return new out-of-core bricks of the store, within the GPU budget, not uploaded: {@link BrickedVolume#stream}
     * them on a GL thread}
     */
    public BrickedVolume bricks() {
        OmeZarr image = source.image();
        return new BrickedVolume(
                source, box, image.slope(), image.intercept(), range, BrickLayout.DEFAULT_PAYLOAD, gpuBudget);
    }

    /**
     * {@return a new feed of {@code bricks}' data through a host cache of the budget, whose loader threads run until
     * it is closed}
     * @param bricks bricks of this store ({@link #bricks})
     */
    public CachedBrickFeed feed(BrickedVolume bricks) {
        return new CachedBrickFeed(source, bricks.layout(), hostBudget, LOADERS);
    }

    /**
     * Reads the coarsest level whole, a small volume for what needs voxels in memory (a histogram, slices).
     * @return the level, its spacing from its scale
     * @throws VolumeException naming the store when a chunk cannot be read
     */
    public Volume readCoarsestLevel() throws VolumeException {
        return source.image().readVolume(source.levelCount() - 1);
    }
}
