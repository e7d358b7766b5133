package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.atomic.AtomicLong;
import tiger.volume.VolumeException;
import tiger.volume.zarr.ZarrArray;

/**
 * Decoded chunks shared by the bricks that overlap them: with a payload of 62 and chunks of 64, a brick overlaps 8
 * chunks and each chunk about 8 bricks, so without it every chunk would be fetched and decoded about 8 times. A
 * chunk is read once even when several threads ask for it at once (the others wait for that read); completed chunks
 * are kept least recently used first, evicted beyond the byte bound (which reads in flight may pass by a chunk
 * each). A failed read is not kept: the next request tries again. Thread-safe; chunks are shared, so callers read
 * them with absolute gets only.
 */
final class ChunkCache {
    private record Key(int level, int kz, int ky, int kx) {}

    private final long maxBytes;
    private final Map<Key, CompletableFuture<ByteBuffer>> chunks = new LinkedHashMap<>(16, 0.75f, true);
    private final AtomicLong reads = new AtomicLong();
    private long bytes;

    /** @param maxBytes the most bytes of completed chunks kept; 0 keeps none (each request reads) */
    ChunkCache(long maxBytes) {
        this.maxBytes = maxBytes;
    }

    /** {@return the chunks read from their store so far} */
    long reads() {
        return reads.get();
    }

    /** Chunk (kz, ky, kx) of {@code array}, level {@code level}, from the cache or read now. */
    ByteBuffer get(ZarrArray array, int level, int kz, int ky, int kx) throws VolumeException {
        Key key = new Key(level, kz, ky, kx);
        int size = array.metadata().chunkBytes();
        CompletableFuture<ByteBuffer> chunk, mine = null;
        synchronized (this) {
            chunk = chunks.get(key);
            if (chunk == null) {
                chunk = mine = new CompletableFuture<>();
                chunks.put(key, mine);
                bytes += size;
                evict();
            }
        }
        if (mine == null) return await(chunk);
        try {
            reads.incrementAndGet();
            mine.complete(array.readChunk(kz, ky, kx));
            synchronized (this) {
                evict(); // now that it is done, the bound holds it too
            }
        } catch (RuntimeException e) {
            synchronized (this) {
                if (chunks.remove(key, mine)) bytes -= size;
            }
            mine.completeExceptionally(e);
            throw e;
        }
        return mine.join();
    }

    /** Drops completed chunks, least recently used first, until the bound holds or only reads in flight remain. */
    private void evict() {
        Iterator<CompletableFuture<ByteBuffer>> lru = chunks.values().iterator();
        while (bytes > maxBytes && lru.hasNext()) {
            CompletableFuture<ByteBuffer> c = lru.next();
            if (c.isDone()) {
                lru.remove();
                bytes -= c.join().capacity();
            }
        }
    }

    private static ByteBuffer await(CompletableFuture<ByteBuffer> chunk) {
        try {
            return chunk.join();
        } catch (CompletionException e) {
            if (e.getCause() instanceof RuntimeException) throw (RuntimeException) e.getCause();
            throw e;
        }
    }
}
