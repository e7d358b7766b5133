package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.ReentrantLock;
import java.util.function.Consumer;
import tiger.volume.StoredRange;
import tiger.volume.VolumeException;

/**
 * The host's bricks of a {@link BrickSource}, loaded in the background on a bounded pool of threads and kept
 * under a byte budget.
 *
 * <p>The renderer posts what a frame wants ({@link #want}: a list, most needed first), which replaces whatever
 * was still pending from earlier frames (bricks already being read finish, and stay as any other); loaders take the
 * pending bricks in that order. It looks bricks up with
 * {@link #resident}, which never waits for a load. A brick is the source box of its key that the {@link BrickLayout}
 * gives (origin {@code b·P − 1}, size {@code P + 2} along each axis), read with clamp to edge.
 *
 * <p>The budget is never exceeded: a load reserves its brick's bytes before it starts, so resident and in-flight
 * bricks together stay within it. To make room a loader evicts the least recently used brick that the latest
 * {@link #want} did not ask for (a lookup or a want counts as a use); when every resident brick is wanted, the
 * remaining wants wait, pending, for the next {@link #want}. A brick whose read fails is not asked for again; the
 * first failure is reported once to the listener, with the source's message (its location and what is wrong), and
 * counted with the others in the {@link Statistics}; the loaders carry on.
 *
 * <p>Thread-safe. The listener is called on a loader thread. {@link #close} stops the loaders.
 */
public final class BrickCache implements AutoCloseable {
    /** How long {@link #close} waits for a loader that is inside a read, in all. */
    private static final long CLOSE_WAIT_MS = 5000;

    /**
     * A resident brick.
     *
     * @param key its key
     * @param data its {@link BrickLayout#boxSize} stored voxels, x fastest, little-endian, read-only, positioned at 0
     * @param min the smallest stored value of the brick, apron included (for empty-space skipping)
     * @param max the largest
     */
    public record Brick(BrickKey key, ByteBuffer data, double min, double max) {}

    /**
     * What the cache holds and does, for the viewer's streaming state and the benchmarks.
     *
     * @param residentBricks the bricks held
     * @param residentBytes their bytes
     * @param loadingBricks the bricks being read now, whose bytes are reserved
     * @param pendingBricks the bricks wanted and not yet started
     * @param bytesFetched the bytes of every brick read so far
     * @param peakBytes the most bytes ever held and reserved at once, never above the budget
     * @param budgetBytes the budget
     * @param failedBricks the bricks whose read failed
     */
    public record Statistics(
            int residentBricks,
            long residentBytes,
            int loadingBricks,
            int pendingBricks,
            long bytesFetched,
            long peakBytes,
            long budgetBytes,
            int failedBricks) {}

    private final BrickSource source;
    private final BrickLayout layout;
    private final long brickBytes, budgetBytes;
    private final Consumer<VolumeException> onFirstFailure;
    private final List<Thread> loaders = new ArrayList<>();

    private final ReentrantLock lock = new ReentrantLock();
    private final Condition work = lock.newCondition();
    /** Resident bricks, least recently used first. */
    private final LinkedHashMap<BrickKey, Brick> resident = new LinkedHashMap<>(16, 0.75f, true);

    private final LinkedHashSet<BrickKey> pending = new LinkedHashSet<>();
    private final Set<BrickKey> wanted = new HashSet<>();
    private final Set<BrickKey> loading = new HashSet<>();
    private final Set<BrickKey> failed = new HashSet<>();
    private long bytesFetched, peakBytes;
    private boolean closed;

    /**
     * A cache of {@code source}'s bricks, its loaders started.
     *
     * @param source where bricks are read
     * @param layout how the source's levels are cut into bricks ({@link BrickLayout#of})
     * @param budgetBytes the most bytes of bricks held and being read at once, at least one brick's
     * @param threads the number of loader threads, at least 1
     * @param onFirstFailure told of the first failed read, once
     * @throws IllegalArgumentException when the layout's levels are not the source's, or for a budget or thread
     *     count out of range
     */
    public BrickCache(
            BrickSource source,
            BrickLayout layout,
            long budgetBytes,
            int threads,
            Consumer<VolumeException> onFirstFailure) {
        boolean sameLevels = layout.levelCount() == source.levelCount();
        for (int l = 0; sameLevels && l < layout.levelCount(); l++) {
            sameLevels = Arrays.equals(layout.dimensions(l), source.dimensions(l));
        }
        if (!sameLevels) throw new IllegalArgumentException("the brick layout is not of " + source.location());
        this.brickBytes = layout.slotTexels() * source.type().bytes();
        if (brickBytes > Integer.MAX_VALUE) throw new IllegalArgumentException("bricks of " + brickBytes + " bytes");
        if (budgetBytes < brickBytes) {
            throw new IllegalArgumentException(
                    "a host budget of " + budgetBytes + " bytes holds no brick of " + brickBytes + " bytes");
        }
        if (threads < 1) throw new IllegalArgumentException("threads must be at least 1: " + threads);
        this.source = source;
        this.layout = layout;
        this.budgetBytes = budgetBytes;
        this.onFirstFailure = onFirstFailure;
        for (int t = 0; t < threads; t++) {
            Thread loader = new Thread(this::load, "tiger-brick-loader-" + t);
            loader.setDaemon(true);
            loaders.add(loader);
            loader.start();
        }
    }

    /** {@return the bytes of one brick, its layout's slot} */
    public long brickBytes() {
        return brickBytes;
    }

    /**
     * Asks for the bricks of a frame, replacing every earlier request not yet started: those of {@code keys} that
     * are neither resident, loading nor failed become pending, in order; the resident ones count as used, the
     * first most recently.
     *
     * @param keys the bricks wanted, most needed first
     * @throws IndexOutOfBoundsException for a key outside the layout's levels or its level's bricks
     */
    public void want(List<BrickKey> keys) {
        for (BrickKey key : keys) layout.origin(key);
        lock.lock();
        try {
            pending.clear();
            wanted.clear();
            wanted.addAll(keys);
            for (int n = keys.size() - 1; n >= 0; n--) resident.get(keys.get(n));
            for (BrickKey key : keys) {
                if (!resident.containsKey(key) && !loading.contains(key) && !failed.contains(key)) pending.add(key);
            }
            work.signalAll();
        } finally {
            lock.unlock();
        }
    }

    /**
     * Looks a brick up without waiting, counting it as used.
     *
     * @param key the brick
     * @return the brick when it is resident
     */
    public Optional<Brick> resident(BrickKey key) {
        lock.lock();
        try {
            return Optional.ofNullable(resident.get(key));
        } finally {
            lock.unlock();
        }
    }

    /** {@return what the cache holds and does now} */
    public Statistics statistics() {
        lock.lock();
        try {
            return new Statistics(
                    resident.size(),
                    resident.size() * brickBytes,
                    loading.size(),
                    pending.size(),
                    bytesFetched,
                    peakBytes,
                    budgetBytes,
                    failed.size());
        } finally {
            lock.unlock();
        }
    }

    /** Stops the loaders: reads in progress are interrupted, and waited for up to 5 s in all. Idempotent. */
    @Override
    public void close() {
        lock.lock();
        try {
            closed = true;
            pending.clear();
            work.signalAll();
        } finally {
            lock.unlock();
        }
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(CLOSE_WAIT_MS);
        for (Thread loader : loaders) loader.interrupt();
        for (Thread loader : loaders) {
            try {
                loader.join(Math.max(1, TimeUnit.NANOSECONDS.toMillis(deadline - System.nanoTime())));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /** A loader: takes the first pending brick it has room for, reads it, makes it resident; until closed. */
    private void load() {
        while (true) {
            BrickKey key;
            lock.lock();
            try {
                while (!closed && (pending.isEmpty() || !reserve())) work.awaitUninterruptibly();
                if (closed) return;
                Iterator<BrickKey> first = pending.iterator();
                key = first.next();
                first.remove();
                loading.add(key);
            } finally {
                lock.unlock();
            }
            Brick brick = null;
            VolumeException failure = null;
            try {
                brick = read(key);
            } catch (VolumeException e) {
                failure = e;
            } catch (RuntimeException e) { // a NaN voxel, or a source's bug: this brick fails, the loader goes on
                failure = new VolumeException(source.location(), "brick " + key + ": " + e.getMessage(), e);
            }
            boolean first = false;
            lock.lock();
            try {
                loading.remove(key);
                if (closed) return;
                if (brick != null) {
                    resident.put(key, brick);
                    bytesFetched += brickBytes;
                } else {
                    first = failed.isEmpty();
                    failed.add(key);
                }
                work.signalAll(); // a failed read returns its reservation
            } finally {
                lock.unlock();
            }
            if (first) onFirstFailure.accept(failure);
        }
    }

    /**
     * Makes room for one more brick, evicting the least recently used unwanted one if need be; false when every
     * resident brick is wanted and there is no room. Called with the lock held.
     */
    private boolean reserve() {
        long used = (resident.size() + loading.size()) * brickBytes;
        if (used + brickBytes > budgetBytes) {
            Iterator<Map.Entry<BrickKey, Brick>> lru = resident.entrySet().iterator();
            boolean evicted = false;
            while (lru.hasNext() && !evicted) {
                if (!wanted.contains(lru.next().getKey())) {
                    lru.remove();
                    evicted = true;
                    used -= brickBytes;
                }
            }
            if (!evicted) return false;
        }
        peakBytes = Math.max(peakBytes, used + brickBytes);
        return true;
    }

    private Brick read(BrickKey key) {
        ByteBuffer data = ByteBuffer.allocateDirect((int) brickBytes).order(ByteOrder.LITTLE_ENDIAN);
        source.read(key.level(), layout.origin(key), layout.boxSize(), data);
        StoredRange range = StoredRange.scan(data, source.type(), 0, layout.slotTexels());
        return new Brick(key, data.flip().asReadOnlyBuffer().order(ByteOrder.LITTLE_ENDIAN), range.lo(), range.hi());
    }
}
