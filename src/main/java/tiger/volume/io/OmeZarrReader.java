package tiger.volume.io;

import java.nio.file.Path;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.zarr.ArrayMetadata;
import tiger.volume.zarr.LocalStore;
import tiger.volume.zarr.OmeZarr;
import tiger.volume.zarr.ZarrStore;

/**
 * A folder (or, through {@link Volumes#read(java.net.URI, ReadOptions)}, an http(s) store) holding an OME-Zarr image or a Zarr v2 array: one level of it ({@link ReadOptions#level()}), read whole
 * into the sink every reader fills, so progress, cancellation and the replacement of NaN voxels (a NaN fill value
 * included) work as for the other formats.
 */
final class OmeZarrReader implements VolumeReader {
    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return LocalStore.holdsZarr(path);
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        return read(new LocalStore(path), path.toString(), options);
    }

    /** Reads one level of the image in {@code store}; {@code source} (its folder or URL) is what messages name. */
    static Volume read(ZarrStore store, String source, ReadOptions options) throws VolumeException {
        OmeZarr image = OmeZarr.open(store);
        OmeZarr.Level level = image.level(options.level());
        ArrayMetadata m = level.array().metadata();
        VoxelSink[] sink = new VoxelSink[1];
        level.array().readRows((offset, row) -> {
            if (sink[0] == null) { // allocated once the size is checked, which readRows does first
                sink[0] = VoxelSink.allocate(
                        source,
                        VoxelGrid.checked(
                                source,
                                m.nx(),
                                m.ny(),
                                m.nz(),
                                m.type(),
                                level.scale()[0],
                                level.scale()[1],
                                level.scale()[2]),
                        options);
            }
            byte[] bytes = new byte[row.remaining()];
            row.get(bytes);
            sink[0].put(offset, bytes);
        });
        return sink[0].build(image.slope(), image.intercept());
    }
}
