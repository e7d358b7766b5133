package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.util.Arrays;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.zarr.ArrayMetadata;
import tiger.volume.zarr.OmeZarr;
import tiger.volume.zarr.ZarrArray;
import tiger.volume.zarr.ZarrStore;

/**
 * The levels of an OME-Zarr image as a brick source: a box is assembled from the chunks it overlaps (up to 8 for a
 * brick with its apron), each read and decoded by its {@link ZarrArray}, so a missing chunk reads as the fill value
 * and a failing one names the store and the chunk's key. Decoded chunks are kept, up to a byte bound, for the
 * neighbouring bricks that overlap them too (about 8 each), so each is fetched about once. The levels are checked when the source is made: one voxel
 * type throughout, and each level's grid, at its scale relative to level 0, spanning level 0's extent to within
 * one of its own voxels, so that a lying {@code multiscales} cannot misplace a level. Thread-safe, as the store is.
 */
public final class OmeZarrBrickSource implements BrickSource {
    private final OmeZarr image;
    private final String location;
    private final ZarrArray[] arrays;
    private final double[][] scales;
    private final ChunkCache chunks;

    /** The bytes of decoded chunks a source keeps by default: 128 chunks of 64³ uint16. */
    public static final long DEFAULT_CHUNK_CACHE_BYTES = 64L << 20;

    /**
     * The source of {@code image}'s levels.
     *
     * @param image an opened image
     * @param location the store, for messages
     * @param chunkCacheBytes the most bytes of decoded chunks kept for neighbouring bricks (more by one chunk per
     *     thread reading), outside any brick cache's budget; 0 keeps none
     * @throws VolumeException naming the store and level when the levels disagree on type or extent
     */
    public OmeZarrBrickSource(OmeZarr image, String location, long chunkCacheBytes) throws VolumeException {
        this.image = image;
        this.location = location;
        this.chunks = new ChunkCache(chunkCacheBytes);
        int n = image.levelCount();
        arrays = new ZarrArray[n];
        scales = new double[n][];
        ArrayMetadata finest = image.level(0).array().metadata();
        double[] finestScale = image.level(0).scale();
        int[] finestDims = {finest.nx(), finest.ny(), finest.nz()};
        for (int l = 0; l < n; l++) {
            OmeZarr.Level level = image.level(l);
            ArrayMetadata m = level.array().metadata();
            String name = "level " + l + " ('" + level.path() + "')";
            if (m.type() != finest.type()) {
                throw new VolumeException(
                        location,
                        name + " holds " + m.type().label() + ", level 0 "
                                + finest.type().label(),
                        null);
            }
            int[] dims = {m.nx(), m.ny(), m.nz()};
            double[] scale = new double[3];
            for (int a = 0; a < 3; a++) {
                scale[a] = level.scale()[a] / finestScale[a];
                // a halving rounds the size up or (other tools) down: within one coarse voxel of level 0's extent
                if (!(Math.abs(dims[a] * scale[a] - finestDims[a]) < scale[a])) {
                    throw new VolumeException(
                            location,
                            name + " is " + dims[0] + "x" + dims[1] + "x" + dims[2] + " voxels of "
                                    + Arrays.toString(level.scale()) + ", which does not span level 0's "
                                    + finestDims[0] + "x" + finestDims[1] + "x" + finestDims[2] + " voxels of "
                                    + Arrays.toString(finestScale) + " along axis " + "xyz".charAt(a)
                                    + "; the store's multiscales metadata is wrong",
                            null);
                }
            }
            arrays[l] = level.array();
            scales[l] = scale;
        }
    }

    /**
     * Opens the OME-Zarr image of {@code store} as a brick source.
     *
     * @param store a folder or remote store
     * @return the source
     * @throws VolumeException naming the store, key and field when the metadata is missing or refused
     */
    public static OmeZarrBrickSource open(ZarrStore store) throws VolumeException {
        return new OmeZarrBrickSource(OmeZarr.open(store), store.location(), DEFAULT_CHUNK_CACHE_BYTES);
    }

    /** {@return the chunks read from the store so far (each decoded chunk kept counts once)} */
    public long chunkReads() {
        return chunks.reads();
    }

    /** {@return the image, for its rescale and each level's translation} */
    public OmeZarr image() {
        return image;
    }

    @Override
    public int levelCount() {
        return arrays.length;
    }

    @Override
    public int[] dimensions(int level) {
        ArrayMetadata m = arrays[level].metadata();
        return new int[] {m.nx(), m.ny(), m.nz()};
    }

    @Override
    public double[] scale(int level) {
        return scales[level].clone();
    }

    @Override
    public VoxelType type() {
        return arrays[0].metadata().type();
    }

    @Override
    public String location() {
        return location;
    }

    @Override
    public void read(int level, int[] origin, int[] size, ByteBuffer dst) throws VolumeException {
        ClampedBox.read(this, level, origin, size, dst, (lo, n, out) -> assemble(level, lo, n, out));
    }

    /** Copies the in-grid box {@code lo}, {@code n} from the chunks it overlaps, row by row of each chunk. */
    private void assemble(int level, int[] lo, int[] n, ByteBuffer out) {
        ZarrArray array = arrays[level];
        ArrayMetadata m = array.metadata();
        int voxel = m.type().bytes(), base = out.position();
        int[] chunk = {m.cx(), m.cy(), m.cz()};
        for (int kz = lo[2] / chunk[2]; kz <= (lo[2] + n[2] - 1) / chunk[2]; kz++) {
            for (int ky = lo[1] / chunk[1]; ky <= (lo[1] + n[1] - 1) / chunk[1]; ky++) {
                for (int kx = lo[0] / chunk[0]; kx <= (lo[0] + n[0] - 1) / chunk[0]; kx++) {
                    ByteBuffer c = chunks.get(array, level, kz, ky, kx);
                    int[] k = {kx, ky, kz}, from = new int[3], to = new int[3];
                    for (int a = 0; a < 3; a++) { // the overlap of chunk and box, in voxels of the level
                        from[a] = Math.max(lo[a], k[a] * chunk[a]);
                        to[a] = Math.min(lo[a] + n[a], (k[a] + 1) * chunk[a]);
                    }
                    int run = (to[0] - from[0]) * voxel;
                    for (int z = from[2]; z < to[2]; z++) {
                        for (int y = from[1]; y < to[1]; y++) {
                            int src = (((z - kz * chunk[2]) * chunk[1] + y - ky * chunk[1]) * chunk[0]
                                            + from[0]
                                            - kx * chunk[0])
                                    * voxel;
                            int dst = base + (((z - lo[2]) * n[1] + y - lo[1]) * n[0] + from[0] - lo[0]) * voxel;
                            out.put(dst, c, src, run);
                        }
                    }
                }
            }
        }
        out.position(base + n[0] * n[1] * n[2] * voxel);
    }
}
