package tiger.volume.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import tiger.volume.TaskProgress;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * A DICOM series: every image of a folder (which must hold one series), or the series of one given file among the
 * images of its folder. Slices are ordered by Image Position (Patient) projected on the slice normal (the cross
 * product of the orientation's row and column directions), or by Instance Number when positions are missing; the
 * slice spacing is the positions' even step, x and y spacing come from Pixel Spacing, and Rescale Slope and
 * Intercept give physical values. Files that are not DICOM are passed over.
 */
final class DicomSeriesReader implements VolumeReader {
    private static final String STAGE = "reading DICOM headers";
    /** How far a gap between slice positions may stray from the typical (median) gap, as a fraction of it. */
    private static final double GAP_TOLERANCE = 0.01;

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return Files.isDirectory(path)
                || (head.length >= 132 && new String(head, 128, 4, StandardCharsets.ISO_8859_1).equals("DICM"));
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        boolean folder = Files.isDirectory(path);
        Path dir = folder ? path : path.toAbsolutePath().getParent();
        List<DicomImage> images = series(path, folder, readImages(dir, options.progress()));
        DicomImage first = images.get(0);
        for (DicomImage image : images) checkMatches(image, first);
        double sz = orderSlices(images);
        VoxelGrid grid = VoxelGrid.checked(dir, first.columns(), first.rows(), images.size(),
                voxelType(first), first.pixelSpacing()[1], first.pixelSpacing()[0], sz);
        List<DataPart> parts = new ArrayList<>(images.size());
        for (DicomImage image : images) parts.add(new DataPart(image.file(), image.pixelOffset(), Compression.NONE, 0));
        return VoxelSource.of(dir, grid, first.order(), parts, first.slope(), first.intercept(), false).read(options);
    }

    private static List<DicomImage> readImages(Path dir, TaskProgress progress) throws VolumeException {
        List<Path> files;
        try (Stream<Path> listing = Files.list(dir)) {
            files = listing.filter(Files::isRegularFile).sorted().collect(Collectors.toList());
        } catch (IOException e) {
            throw VolumeFiles.failure(dir, e);
        }
        List<DicomImage> images = new ArrayList<>();
        for (int n = 0; n < files.size(); n++) {
            progress.report(STAGE, n / (double) files.size());
            DicomParser.parse(files.get(n)).ifPresent(images::add);
        }
        if (images.isEmpty()) throw new VolumeException(dir, "holds no DICOM images");
        return images;
    }

    /** The images of the one series in a folder, or of the given file's series. */
    private static List<DicomImage> series(Path path, boolean folder, List<DicomImage> images) throws VolumeException {
        Map<String, List<DicomImage>> bySeries = images.stream()
                .collect(Collectors.groupingBy(DicomImage::seriesUid, TreeMap::new, Collectors.toList()));
        if (!folder) {
            Path file = path.toAbsolutePath().normalize();
            DicomImage chosen = images.stream().filter(i -> i.file().toAbsolutePath().normalize().equals(file)).findFirst()
                    .orElseThrow(() -> new VolumeException(path, "holds no DICOM image"));
            return bySeries.get(chosen.seriesUid());
        }
        if (bySeries.size() > 1) {
            String counts = bySeries.entrySet().stream().map(e -> e.getKey() + " (" + e.getValue().size() + " files)")
                    .collect(Collectors.joining(", "));
            throw new VolumeException(path, "holds " + bySeries.size() + " series: " + counts
                    + "; open one file of the series wanted");
        }
        return images;
    }

    private static void checkMatches(DicomImage image, DicomImage first) throws VolumeException {
        requireSame(image, first, "image size", image.rows() == first.rows() && image.columns() == first.columns());
        requireSame(image, first, "pixel type", image.bitsAllocated() == first.bitsAllocated() && image.signed() == first.signed());
        requireSame(image, first, "transfer syntax byte order", image.order() == first.order());
        requireSame(image, first, "pixel spacing", Arrays.equals(image.pixelSpacing(), first.pixelSpacing()));
        requireSame(image, first, "rescale slope or intercept",
                image.slope() == first.slope() && image.intercept() == first.intercept());
    }

    private static void requireSame(DicomImage image, DicomImage first, String what, boolean same) throws VolumeException {
        if (!same) {
            throw new VolumeException(image.file(), "differs from " + first.file().getFileName() + " in its " + what
                    + "; a volume needs the same in every slice");
        }
    }

    /** Sorts the slices along their normal (or by instance number) and returns the slice spacing. */
    private static double orderSlices(List<DicomImage> images) throws VolumeException {
        if (images.stream().anyMatch(i -> i.position() == null)) {
            images.sort(Comparator.comparingInt(DicomImage::instanceNumber));
            return images.get(0).sliceSpacing();
        }
        double[] normal = normal(images.get(0).orientation());
        images.sort(Comparator.comparingDouble(i -> dot(i.position(), normal)));
        if (images.size() == 1) return images.get(0).sliceSpacing();
        int last = images.size() - 1;
        double[] gaps = new double[last];
        for (int k = 0; k < last; k++) gaps[k] = dot(images.get(k
                + 1).position(), normal) - dot(images.get(k).position(), normal);
        double typical = Arrays.stream(gaps).sorted().toArray()[last / 2];
        for (int k = 0; k < last; k++) {
            DicomImage a = images.get(k), b = images.get(k + 1);
            if (gaps[k] == 0) throw new VolumeException(b.file(), "lies at the same position as " + a.file().getFileName());
            if (Math.abs(gaps[k] - typical) > GAP_TOLERANCE * typical) {
                throw new VolumeException(b.file(), "lies " + gaps[k] + " from " + a.file().getFileName() + " where the other"
                        + " slices are " + typical + " apart; a volume needs evenly spaced slices (is one missing?)");
            }
        }
        return (dot(images.get(last).position(), normal) - dot(images.get(0).position(), normal)) / last;
    }

    /** The slice normal: row direction × column direction, or +z without an orientation. */
    private static double[] normal(double[] orientation) {
        if (orientation == null) return new double[] {0, 0, 1};
        double[] r = Arrays.copyOfRange(orientation, 0, 3), c = Arrays.copyOfRange(orientation, 3, 6);
        return new double[] {r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2], r[0] * c[1] - r[1] * c[0]};
    }

    private static double dot(double[] a, double[] b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

    private static VoxelType voxelType(DicomImage image) {
        if (image.bitsAllocated() == 8) return image.signed() ? VoxelType.INT8 : VoxelType.UINT8;
        return image.signed() ? VoxelType.INT16 : VoxelType.UINT16;
    }
}
