package tiger.volume.io;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * A series of one file per slice, named by a printf-style pattern ({@code CThead.%d}, {@code %03d.raw.gz}) over the
 * options' {@link SliceRange}: headerless slices (plain or gzip) with the options' {@link RawLayout}, or 8/16-bit
 * greyscale PNG or TIFF images. Every file is checked to exist before anything is allocated.
 */
final class SliceSeriesReader implements VolumeReader {
    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return options.slices().isPresent()
                || (path.getFileName() != null
                        && SlicePattern.isPattern(path.getFileName().toString())
                        && !Files.exists(path));
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        SliceRange range = options.slices()
                .orElseThrow(() -> new VolumeException(
                        path, "a slice series needs the index range of its files (option --slices FIRST LAST)"));
        Path name = path.getFileName();
        if (name == null) throw new VolumeException(path, "names no slice file pattern");
        SlicePattern pattern = SlicePattern.parse(path, path.toAbsolutePath().getParent(), name.toString());
        List<Path> files = pattern.files(path, range.first(), range.last(), 1);
        for (Path file : files) {
            if (!Files.isRegularFile(file))
                throw new VolumeException(file, "slice file is missing (series " + path + ")");
        }
        if (ImageSlices.isImage(VolumeFiles.head(files.get(0), ImageSlices.MAGIC_BYTES))) {
            return ImageSlices.read(path, files, options);
        }
        return readHeaderless(path, files, options);
    }

    private static Volume readHeaderless(Path path, List<Path> files, ReadOptions options) throws VolumeException {
        RawLayout layout = options.raw()
                .orElseThrow(() -> new VolumeException(
                        path, "headerless slices need their layout (option --raw NX NY 0 TYPE ENDIAN [SX SY SZ])"));
        if (layout.nz() != 0 && layout.nz() != files.size()) {
            throw new VolumeException(
                    path, "layout says nz = " + layout.nz() + " but the range names " + files.size() + " slices");
        }
        VoxelGrid grid = VoxelGrid.checked(
                path, layout.nx(), layout.ny(), files.size(), layout.type(), layout.sx(), layout.sy(), layout.sz());
        List<DataPart> parts = new ArrayList<>(files.size());
        for (Path file : files) parts.add(DataPart.sniffed(file));
        return VoxelSource.headerless(path, grid, layout.order(), parts).read(options);
    }
}
