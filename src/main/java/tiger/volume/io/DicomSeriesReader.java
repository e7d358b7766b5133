package tiger.volume.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import java.util.stream.Collectors;
import java.util.stream.IntStream;
import java.util.stream.Stream;
import tiger.math.Mat4;
import tiger.volume.TaskProgress;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * A DICOM series: the largest series of a folder (or the one {@link ReadOptions#series} names), or the series of one
 * given file among the images of its folder. Its slices are the frames of its images, single- or multi-frame,
 * ordered by position projected on the slice normal (the cross product of the orientation's row and column
 * directions), or by Instance Number and frame when positions are missing; frames that repeat a position are
 * time points, of which {@link ReadOptions#frame} picks one. The slice spacing is the positions' even step, x and
 * y spacing come from Pixel Spacing, and Rescale Slope and Intercept, or a Modality LUT, give physical values.
 * Files that are not DICOM are passed over. Native frames are copied straight from the files; compressed ones are
 * decoded on a few threads.
 */
final class DicomSeriesReader implements VolumeReader {
    private static final String STAGE = "reading DICOM headers";
    /** How far a gap between slice positions may stray from the typical (median) gap, as a fraction of it. */
    private static final double GAP_TOLERANCE = 0.01;

    /** One slice of the volume: frame {@code frame} of {@code image}, at {@code position} (null when unknown). */
    private record Slice(DicomImage image, int frame, double[] position) {}

    /** A file of the folder: its series (null when it broke before saying) and either its image or its failure. */
    private record Entry(Path file, String seriesUid, DicomImage image, VolumeException failure) {
        int frames() {
            return image == null ? 1 : image.frames();
        }
    }

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return Files.isDirectory(path) || DicomParser.start(head) != DicomParser.Start.NONE;
    }

    @Override
    public boolean readsTimePoints() {
        return true;
    }

    @Override
    public boolean readsSeries() {
        return true;
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        boolean folder = Files.isDirectory(path);
        Path dir = folder ? path : path.toAbsolutePath().getParent();
        List<String> warnings = new ArrayList<>();
        List<Entry> entries = readEntries(dir, options.progress());
        if (entries.isEmpty()) throw new VolumeException(dir, "holds no DICOM images");
        List<DicomImage> images = series(path, folder, entries, options, warnings);
        DicomImage first = images.get(0);
        for (DicomImage image : images) checkMatches(image, first);
        List<Slice> slices = timePoint(dir, slices(images), options.frame());
        double sz = orderSlices(slices);
        VoxelGrid grid = VoxelGrid.checked(
                dir,
                first.columns(),
                first.rows(),
                slices.size(),
                first.voxelType(),
                first.pixelSpacing()[1],
                first.pixelSpacing()[0],
                sz);
        StoredBits bits = new StoredBits(first.bitsAllocated(), first.bitsStored(), first.signed());
        double slope = first.lut() == null ? first.slope() : 1, intercept = first.lut() == null ? first.intercept() : 0;
        Volume volume = images.stream().allMatch(DicomImage::copiesFrames)
                ? VoxelSource.of(dir, grid, first.order(), parts(slices), slope, intercept, false)
                        .withStoredBits(bits)
                        .read(options)
                : decode(dir, grid, slices, bits, options).build(slope, intercept);
        if (first.lut() != null) volume = first.lut().apply(volume);
        for (DicomImage image : images) warnings.addAll(image.warnings());
        volume = volume.withWarnings(warnings.stream().distinct().collect(Collectors.toList()));
        Mat4 affine = affine(slices);
        if (affine != null) volume = volume.withAffine(affine);
        return first.window() == null
                ? volume
                : volume.withWindow(new ValueRange(first.window()[0], first.window()[1]));
    }

    /**
     * The series of {@code dir}, in UID order, each with its size and, if it cannot be read, its first file's
     * refusal; empty for a folder without DICOM images.
     */
    static List<DicomSeriesSummary> summaries(Path dir) throws VolumeException {
        List<DicomSeriesSummary> summaries = new ArrayList<>();
        for (Map.Entry<String, List<Entry>> series :
                bySeries(readEntries(dir, ReadOptions.defaults().progress())).entrySet()) {
            List<Entry> files = series.getValue();
            String refusal = files.stream()
                    .filter(e -> e.failure() != null)
                    .map(e -> e.failure().getMessage())
                    .findFirst()
                    .orElse(null);
            summaries.add(new DicomSeriesSummary(
                    series.getKey(),
                    files.size(),
                    files.stream().mapToLong(Entry::frames).sum(),
                    refusal));
        }
        return summaries;
    }

    /** The entries whose series is known, by series UID. */
    private static Map<String, List<Entry>> bySeries(List<Entry> entries) {
        return entries.stream()
                .filter(e -> e.seriesUid() != null)
                .collect(Collectors.groupingBy(Entry::seriesUid, TreeMap::new, Collectors.toList()));
    }

    /**
     * Every DICOM file of {@code dir} that holds pixels, in file order, read on the common pool's threads (a header
     * costs more to parse than to read). A file that cannot be read is kept with its failure, which fails a read
     * only where it matters ({@link #series}).
     */
    private static List<Entry> readEntries(Path dir, TaskProgress progress) throws VolumeException {
        List<Path> files;
        try (Stream<Path> listing = Files.list(dir)) {
            files = listing.filter(Files::isRegularFile).sorted().collect(Collectors.toList());
        } catch (IOException e) {
            throw VolumeFiles.failure(dir, e);
        }
        Entry[] entries = new Entry[files.size()];
        int[] done = {0};
        IntStream.range(0, files.size()).parallel().forEach(n -> {
            entries[n] = entry(files.get(n));
            synchronized (done) {
                progress.report(STAGE, ++done[0] / (double) files.size());
            }
        });
        return Arrays.stream(entries).filter(Objects::nonNull).collect(Collectors.toList());
    }

    /**
     * The file's entry; null when it is no DICOM image. A broken one has its failure and the series UID it gave
     * before it broke off, or none.
     */
    private static Entry entry(Path file) {
        DicomFile dicom;
        DicomElements[] header = {null};
        try {
            dicom = DicomParser.parse(file, started -> header[0] = started).orElse(null);
        } catch (VolumeException e) {
            String uid = header[0] == null ? "" : header[0].text(DicomTags.SERIES_UID);
            return new Entry(file, uid.isEmpty() ? null : uid, null, e);
        }
        if (dicom == null) return null;
        String uid = dicom.elements().text(DicomTags.SERIES_UID);
        try {
            return new Entry(file, uid, DicomImage.of(dicom), null);
        } catch (VolumeException e) {
            return new Entry(file, uid, null, e);
        }
    }

    /**
     * The images of the series read: the given file's, the one the options name, or the largest (most frames);
     * the others are named in a warning. A broken file fails the read when it is in that series, or, its series
     * unknown, when the folder is read; beside a named file it is only named in a warning.
     */
    private static List<DicomImage> series(
            Path path, boolean folder, List<Entry> entries, ReadOptions options, List<String> warnings)
            throws VolumeException {
        Map<String, List<Entry>> bySeries = bySeries(entries);
        List<Entry> unknown =
                entries.stream().filter(e -> e.seriesUid() == null).collect(Collectors.toList());
        // a folder read reads the folder; a named file's broken siblings matter only if they are in its series
        if (folder && !unknown.isEmpty()) throw unknown.get(0).failure();
        String chosen;
        if (!folder) {
            Path file = path.toAbsolutePath().normalize();
            Entry named = entries.stream()
                    .filter(e -> e.file().toAbsolutePath().normalize().equals(file))
                    .findFirst()
                    .orElseThrow(() -> new VolumeException(
                            path,
                            VolumeFiles.compressionOf(path) == Compression.GZIP
                                    ? "is gzip-compressed; DICOM files are read as stored (gunzip it first)"
                                    : "holds no DICOM image"));
            if (named.seriesUid() == null) throw named.failure();
            chosen = named.seriesUid();
            if (!unknown.isEmpty()) {
                warnings.add("skipped " + unknown.size() + " file(s) of the folder broken before they name their"
                        + " series, such as " + unknown.get(0).failure().getMessage());
            }
        } else if (options.series().isPresent()) {
            chosen = options.series().get();
            if (!bySeries.containsKey(chosen)) {
                throw new VolumeException(path, "holds no series " + chosen + "; it holds " + describe(bySeries));
            }
        } else {
            chosen = bySeries.entrySet().stream()
                    .max(Comparator.comparingLong(
                            e -> e.getValue().stream().mapToLong(Entry::frames).sum()))
                    .orElseThrow()
                    .getKey();
        }
        if (folder && bySeries.size() > 1) {
            warnings.add("the folder holds " + bySeries.size() + " series: " + describe(bySeries) + "; read " + chosen
                    + (options.series().isPresent() ? "" : ", the largest") + " (--series UID reads another)");
        }
        List<DicomImage> images = new ArrayList<>();
        for (Entry e : bySeries.get(chosen)) {
            if (e.failure() != null) throw e.failure();
            images.add(e.image());
        }
        return images;
    }

    /** For messages: each series' UID and size. */
    private static String describe(Map<String, List<Entry>> bySeries) {
        return bySeries.entrySet().stream()
                .map(e -> (e.getKey().isEmpty() ? "(no UID)" : e.getKey()) + " ("
                        + e.getValue().size() + " files, "
                        + e.getValue().stream().mapToLong(Entry::frames).sum() + " frames)")
                .collect(Collectors.joining(", "));
    }

    private static void checkMatches(DicomImage image, DicomImage first) throws VolumeException {
        requireSame(image, first, "image size", image.rows() == first.rows() && image.columns() == first.columns());
        requireSame(
                image,
                first,
                "pixel type",
                image.bitsAllocated() == first.bitsAllocated()
                        && image.bitsStored() == first.bitsStored()
                        && image.signed() == first.signed());
        requireSame(image, first, "transfer syntax byte order", image.order() == first.order());
        requireSame(image, first, "pixel spacing", Arrays.equals(image.pixelSpacing(), first.pixelSpacing()));
        requireSame(
                image,
                first,
                "rescale slope or intercept",
                image.slope() == first.slope() && image.intercept() == first.intercept());
        requireSame(
                image,
                first,
                "Modality LUT",
                image.lut() == null
                        ? first.lut() == null
                        : first.lut() != null
                                && image.lut().first() == first.lut().first()
                                && Arrays.equals(
                                        image.lut().table(), first.lut().table()));
    }

    private static void requireSame(DicomImage image, DicomImage first, String what, boolean same)
            throws VolumeException {
        if (!same) {
            throw new VolumeException(
                    image.file(),
                    "differs from " + first.file().getFileName() + " in its " + what
                            + "; a volume needs the same in every slice");
        }
    }

    /** Every frame of every image, images in Instance Number order, frames in file order. */
    private static List<Slice> slices(List<DicomImage> images) {
        List<DicomImage> byInstance = new ArrayList<>(images);
        byInstance.sort(Comparator.comparingInt(DicomImage::instanceNumber));
        List<Slice> slices = new ArrayList<>();
        boolean positioned = images.stream().allMatch(i -> i.positions() != null);
        for (DicomImage image : byInstance) {
            for (int n = 0; n < image.frames(); n++)
                slices.add(new Slice(image, n, positioned ? image.positions()[n] : null));
        }
        return slices;
    }

    /**
     * The slices of time point {@code t}: where positions repeat, the slices at each position are that position's
     * time points in order, and all positions must have as many.
     */
    private static List<Slice> timePoint(Path dir, List<Slice> slices, int t) throws VolumeException {
        if (slices.get(0).position() == null) {
            if (t != 0)
                throw new VolumeException(
                        dir, "has no positions to tell time points apart; --frame " + t + " cannot be read");
            return slices;
        }
        Map<String, List<Slice>> byPosition = new LinkedHashMap<>();
        for (Slice s : slices)
            byPosition
                    .computeIfAbsent(Arrays.toString(s.position()), p -> new ArrayList<>())
                    .add(s);
        int points = byPosition.values().iterator().next().size();
        for (List<Slice> at : byPosition.values()) {
            if (at.size() != points) {
                throw new VolumeException(
                        dir,
                        "has " + at.size() + " slices at one position and " + points
                                + " at another; a volume needs the same number of time points at each");
            }
        }
        if (t >= points) {
            throw new VolumeException(
                    dir, "has " + points + " time point(s) (--frame 0 to " + (points - 1) + "), not " + t);
        }
        return byPosition.values().stream().map(at -> at.get(t)).collect(Collectors.toCollection(ArrayList::new));
    }

    /** Sorts the slices along their normal (kept in instance and frame order without positions); the slice spacing. */
    private static double orderSlices(List<Slice> slices) throws VolumeException {
        DicomImage first = slices.get(0).image();
        if (slices.get(0).position() == null) return first.sliceSpacing();
        double[] normal = normal(first.orientation());
        slices.sort(Comparator.comparingDouble(s -> dot(s.position(), normal)));
        if (slices.size() == 1) return first.sliceSpacing();
        int last = slices.size() - 1;
        double[] gaps = new double[last];
        for (int k = 0; k < last; k++)
            gaps[k] = dot(slices.get(k + 1).position(), normal)
                    - dot(slices.get(k).position(), normal);
        double typical = Arrays.stream(gaps).sorted().toArray()[last / 2];
        for (int k = 0; k < last; k++) {
            String a = name(slices.get(k)), b = name(slices.get(k + 1));
            Path at = slices.get(k + 1).image().file();
            if (gaps[k] == 0) throw new VolumeException(at, b + " lies at the same position as " + a);
            if (Math.abs(gaps[k] - typical) > GAP_TOLERANCE * typical) {
                throw new VolumeException(
                        at,
                        b + " lies " + gaps[k] + " from " + a + " where the other" + " slices are " + typical
                                + " apart; a volume needs evenly spaced slices (is one missing?)");
            }
        }
        return (dot(slices.get(last).position(), normal) - dot(slices.get(0).position(), normal)) / last;
    }

    /**
     * Index to RAS+: i along the row direction by the column spacing, j along the column direction by the row
     * spacing, k from the first (sorted) slice's position to the last's in even steps (the normal times the slice
     * spacing for one slice); DICOM's LPS turned to RAS by negating x and y. Null without orientation or positions.
     */
    private static Mat4 affine(List<Slice> slices) {
        DicomImage first = slices.get(0).image();
        double[] o = first.orientation(), p0 = slices.get(0).position();
        if (o == null || p0 == null) return null;
        int last = slices.size() - 1;
        double[] step = new double[3], normal = normal(o);
        for (int d = 0; d < 3; d++) {
            step[d] = last == 0
                    ? normal[d] * first.sliceSpacing()
                    : (slices.get(last).position()[d] - p0[d]) / last;
        }
        double dx = first.pixelSpacing()[1], dy = first.pixelSpacing()[0];
        double[] rows = new double[16];
        for (int d = 0; d < 3; d++) {
            double flip = d < 2 ? -1 : 1;
            rows[4 * d] = flip * o[d] * dx;
            rows[4 * d + 1] = flip * o[3 + d] * dy;
            rows[4 * d + 2] = flip * step[d];
            rows[4 * d + 3] = flip * p0[d];
        }
        rows[15] = 1;
        return Mat4.ofRows(rows);
    }

    /** For messages: the slice's file, and its frame in a multi-frame image. */
    private static String name(Slice s) {
        return s.image().frames() == 1 ? "it" : "frame " + s.frame();
    }

    /** The slice normal: row direction × column direction, or +z without an orientation. */
    static double[] normal(double[] orientation) {
        if (orientation == null) return new double[] {0, 0, 1};
        double[] r = Arrays.copyOfRange(orientation, 0, 3), c = Arrays.copyOfRange(orientation, 3, 6);
        return new double[] {r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2], r[0] * c[1] - r[1] * c[0]};
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    /** Native frames where they lie: in the file, or in its deflated data set. */
    private static List<DataPart> parts(List<Slice> slices) {
        List<DataPart> parts = new ArrayList<>(slices.size());
        for (Slice s : slices) {
            DicomPixelData p = s.image().pixels();
            long at = p.offset() + s.frame() * s.image().frameBytes();
            parts.add(
                    p.isDeflated()
                            ? new DataPart(s.image().file(), p.streamStart(), Compression.DEFLATE, at)
                            : new DataPart(s.image().file(), at, Compression.NONE, 0));
        }
        return parts;
    }

    /** Decodes every slice into a new sink, on the common pool's threads; slices are independent. */
    private static VoxelSink decode(Path dir, VoxelGrid grid, List<Slice> slices, StoredBits bits, ReadOptions options)
            throws VolumeException {
        VoxelSink sink = VoxelSink.allocate(dir, grid, options);
        long sliceBytes = grid.sliceBytes();
        try {
            IntStream.range(0, slices.size()).parallel().forEach(k -> {
                Slice s = slices.get(k);
                try {
                    byte[] bytes = DicomFrames.read(s.image(), s.frame());
                    if (bits.needed())
                        bits.apply(java.nio.ByteBuffer.wrap(bytes).order(java.nio.ByteOrder.LITTLE_ENDIAN));
                    sink.put(k * sliceBytes, bytes);
                    sink.scan(k * sliceBytes, sliceBytes);
                } catch (VolumeException e) {
                    throw new DecodeFailure(e);
                }
            });
        } catch (DecodeFailure e) {
            throw e.failure;
        }
        return sink;
    }

    /** Carries a slice's VolumeException out of the parallel loop. */
    private static final class DecodeFailure extends RuntimeException {
        private static final long serialVersionUID = 1L;
        final transient VolumeException failure;

        DecodeFailure(VolumeException failure) {
            super(failure.getMessage(), failure, false, false);
            this.failure = failure;
        }
    }
}
