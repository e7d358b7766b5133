package tiger.volume.zarr;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.Executor;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * One Zarr v2 array of a store, its metadata validated when opened. Reads one chunk at a time, the unit a brick
 * cache asks for, or the whole array into a {@link Volume} when it fits. Thread-safe as its store is.
 */
public final class ZarrArray {
    private final ZarrStore store;
    private final String prefix;
    private final ArrayMetadata metadata;

    private ZarrArray(ZarrStore store, String prefix, ArrayMetadata metadata) {
        this.store = store;
        this.prefix = prefix;
        this.metadata = metadata;
    }

    /**
     * Opens the array at {@code prefix} of {@code store}, reading and validating its {@code .zarray}.
     * @param store the store
     * @param prefix the array's key prefix, "" for an array at the store's root
     * @return the array
     * @throws VolumeException naming the store, key and field when the metadata is missing or refused
     */
    public static ZarrArray open(ZarrStore store, String prefix) throws VolumeException {
        String key = StoreKey.join(prefix, ".zarray");
        byte[] bytes = store.read(key, MetadataJson.MAX_BYTES)
                .orElseThrow(() -> new VolumeException(store.location(), "no Zarr array at '" + key + "'", null));
        return new ZarrArray(store, prefix, ArrayMetadata.parse(store, key, MetadataJson.parse(store, key, bytes)));
    }

    /** {@return the array's validated metadata} */
    public ArrayMetadata metadata() {
        return metadata;
    }

    /** {@return the store and key prefix, for messages} */
    public String location() {
        return store.location() + (prefix.isEmpty() ? "" : " " + prefix);
    }

    /**
     * Reads chunk (cz, cy, cx): its voxels as stored, x fastest, in one little-endian buffer of
     * {@link ArrayMetadata#chunkBytes()}, whole even at the array's far edges (where Zarr stores padding); an
     * unwritten chunk is all fill value.
     * @param cz the chunk's index along z, in {@code [0, chunksZ)}
     * @param cy along y
     * @param cx along x
     * @return the chunk's voxels
     * @throws VolumeException naming the chunk's key: a store failure, or a chunk that decodes to the wrong size
     */
    public ByteBuffer readChunk(int cz, int cy, int cx) throws VolumeException {
        ArrayMetadata m = metadata;
        if (cz < 0 || cz >= m.chunksZ() || cy < 0 || cy >= m.chunksY() || cx < 0 || cx >= m.chunksX()) {
            throw new IndexOutOfBoundsException("chunk (" + cz + ", " + cy + ", " + cx + ") outside the grid "
                    + m.chunksZ() + "x" + m.chunksY() + "x" + m.chunksX());
        }
        String key = chunkKey(cz, cy, cx);
        int bytes = m.chunkBytes();
        Optional<byte[]> stored = store.read(key, m.codec().maxStoredBytes(bytes));
        if (stored.isEmpty()) return filled(bytes);
        byte[] decoded;
        try {
            decoded = m.codec().decode(stored.get(), bytes);
        } catch (IOException e) {
            throw new VolumeException(store.location(), "chunk '" + key + "' " + e.getMessage(), e);
        }
        ByteBuffer chunk = ByteBuffer.wrap(decoded).order(m.order());
        return m.order() == ByteOrder.LITTLE_ENDIAN || m.type().bytes() == 1
                ? chunk.order(ByteOrder.LITTLE_ENDIAN)
                : littleEndian(chunk, m.type().bytes());
    }

    /**
     * Reads chunk (cz, cy, cx) on {@code executor}, for a cache that must not wait on the store.
     * @param cz the chunk's index along z
     * @param cy along y
     * @param cx along x
     * @param executor where the read and decoding run
     * @return the chunk's voxels as {@link #readChunk} gives them, or the VolumeException it threw
     */
    public CompletableFuture<ByteBuffer> readChunkAsync(int cz, int cy, int cx, Executor executor) {
        return CompletableFuture.supplyAsync(() -> readChunk(cz, cy, cx), executor);
    }

    /** Receives an array's voxels a row at a time. */
    public interface RowTarget {
        /**
         * Takes one row of voxels.
         * @param offset where the row goes: its first byte's offset in the whole array, x fastest, then y, then z
         * @param row the row's voxels, little-endian, from its position to its limit
         */
        void put(long offset, ByteBuffer row);
    }

    /**
     * Reads the whole array, chunk by chunk, passing each row of each chunk (clipped to the array) to
     * {@code target}: every voxel exactly once, in no particular order, from the calling thread.
     * @param target where the rows go, a destination of one volume
     * @throws VolumeException when the array exceeds the 2 GiB one volume holds (before anything is read), or a
     *         chunk cannot be read
     */
    public void readRows(RowTarget target) throws VolumeException {
        ArrayMetadata m = metadata;
        if (m.byteCount() > Integer.MAX_VALUE - 8) {
            throw new VolumeException(
                    location(),
                    m.nx() + "x" + m.ny() + "x" + m.nz() + " " + m.type().label()
                            + " is " + m.byteCount()
                            + " bytes, more than the 2 GiB one volume holds; pick a coarser level"
                            + " (--level N)",
                    null);
        }
        int voxel = m.type().bytes();
        for (int cz = 0; cz < m.chunksZ(); cz++) {
            for (int cy = 0; cy < m.chunksY(); cy++) {
                for (int cx = 0; cx < m.chunksX(); cx++) {
                    ByteBuffer chunk = readChunk(cz, cy, cx);
                    int x0 = cx * m.cx(), y0 = cy * m.cy(), z0 = cz * m.cz();
                    int w = Math.min(m.cx(), m.nx() - x0),
                            h = Math.min(m.cy(), m.ny() - y0),
                            d = Math.min(m.cz(), m.nz() - z0);
                    for (int z = 0; z < d; z++) {
                        for (int y = 0; y < h; y++) {
                            int from = ((z * m.cy() + y) * m.cx()) * voxel;
                            long to = (x0 + (long) m.nx() * ((y0 + y) + (long) m.ny() * (z0 + z))) * voxel;
                            target.put(
                                    to,
                                    chunk.duplicate()
                                            .position(from)
                                            .limit(from + w * voxel)
                                            .slice()
                                            .order(ByteOrder.LITTLE_ENDIAN));
                        }
                    }
                }
            }
        }
    }

    /**
     * Reads the whole array into a volume.
     * @param sx the spacing along x
     * @param sy along y
     * @param sz along z
     * @param slope the rescale slope to physical values
     * @param intercept the rescale intercept
     * @return the volume
     * @throws VolumeException when the array exceeds what one volume holds, a chunk cannot be read, or a float
     *         voxel is not finite
     */
    public Volume readVolume(double sx, double sy, double sz, double slope, double intercept) throws VolumeException {
        ArrayMetadata m = metadata;
        Volume.Builder b = Volume.builder(m.nx(), m.ny(), m.nz(), m.type())
                .spacing(sx, sy, sz)
                .rescale(slope, intercept);
        ByteBuffer[] volume = new ByteBuffer[1];
        readRows((offset, row) -> {
            if (volume[0] == null) volume[0] = b.allocate();
            volume[0].put((int) offset, row, 0, row.remaining());
        });
        try {
            return b.build();
        } catch (IllegalArgumentException e) {
            throw new VolumeException(location(), e.getMessage(), e);
        }
    }

    /** The key of chunk (cz, cy, cx), with zeros for the leading axes of size 1. */
    String chunkKey(int cz, int cy, int cx) {
        String sep = metadata.separator();
        StringBuilder key = new StringBuilder();
        for (int a = 0; a < metadata.rank() - 3; a++) key.append('0').append(sep);
        key.append(cz).append(sep).append(cy).append(sep).append(cx);
        return StoreKey.join(prefix, key.toString());
    }

    private ByteBuffer filled(int bytes) {
        ByteBuffer chunk = ByteBuffer.allocate(bytes).order(ByteOrder.LITTLE_ENDIAN);
        double fill = metadata.fill();
        if (fill == 0 && Double.doubleToRawLongBits(fill) == 0) return chunk;
        VoxelType type = metadata.type();
        for (int at = 0; at < bytes; at += type.bytes()) Voxels.put(chunk, at, type, fill);
        return chunk;
    }

    /** A little-endian copy of the big-endian voxels of {@code big}, converted by the view buffers. */
    private static ByteBuffer littleEndian(ByteBuffer big, int width) {
        ByteBuffer little = ByteBuffer.allocate(big.capacity()).order(ByteOrder.LITTLE_ENDIAN);
        switch (width) {
            case 2:
                little.asShortBuffer().put(big.asShortBuffer());
                break;
            case 4:
                little.asIntBuffer().put(big.asIntBuffer());
                break;
            case 8:
                little.asLongBuffer().put(big.asLongBuffer());
                break;
            default:
                throw new AssertionError(width);
        }
        return little;
    }
}
