package tiger.volume.io;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.TreeSet;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Philips PAR/REC (PAR versions 4 to 4.2): the text {@code .PAR} has one line per image (slice number, echo,
 * dynamic, cardiac phase, image type, index in the REC, bits, recon size, rescale intercept and slope, ..., slice
 * thickness and gap, pixel spacing), the {@code .REC} the unsigned little-endian images. Each slice is scaled to
 * the value the scanner displays, {@code PV·RS + RI} (nibabel's default "dv" scaling), into float32, slices in
 * slice-number order; dynamics are time points, one read at a time ({@link ReadOptions#frame}). Spacing is the pixel
 * spacing and slice thickness + gap, as nibabel has it. No affine: the PAR's angulation and off-centre define one
 * in the scanner's frame, left for a later change, so the volume is not placed in the patient.
 */
final class ParRecReader implements VolumeReader {
    /** Far above any real PAR (a few hundred kB for thousands of images). */
    private static final long MAX_PAR_BYTES = 16 << 20;
    /** Columns of an image line up to the pixel spacing, the same in versions 4, 4.1 and 4.2. */
    private static final int COLUMNS = 30;

    private static final int SLICE = 0, ECHO = 1, DYNAMIC = 2, PHASE = 3, TYPE = 4, INDEX = 6, BITS = 7;
    private static final int RECON_X = 9, RECON_Y = 10, INTERCEPT = 11, SLOPE = 12, THICKNESS = 22, GAP = 23;
    private static final int SPACING_X = 28, SPACING_Y = 29;

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name = path.getFileName() == null ? "" : path.getFileName().toString();
        return name.endsWith(".PAR") || name.endsWith(".par") || name.endsWith(".REC") || name.endsWith(".rec");
    }

    @Override
    public boolean readsTimePoints() {
        return true;
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        Path par = companion(path, "PAR", path);
        Path rec = companion(path, "REC", par);
        List<String> lines = lines(par);
        List<double[]> images = images(par, lines);
        for (int column : new int[] {ECHO, PHASE, TYPE}) {
            long distinct = images.stream()
                    .mapToDouble(image -> image[column])
                    .distinct()
                    .count();
            if (distinct > 1) {
                throw new VolumeException(
                        par,
                        "holds " + distinct + " "
                                + new String[] {"", "echoes", "", "cardiac phases", "image types"}[column]
                                + "; only PAR/REC files of one echo, phase and image type (time points as dynamics) are read");
            }
        }
        TreeSet<Double> dynamics = new TreeSet<>();
        for (double[] image : images) dynamics.add(image[DYNAMIC]);
        String declared = declared(lines, "Max. number of dynamics");
        if (declared != null && !declared.equals(String.valueOf(dynamics.size()))) {
            throw new VolumeException(
                    par,
                    "says it holds " + declared + " dynamics but lists images of " + dynamics.size() + " (truncated?)");
        }
        long frame = TimePoints.pick(par, dynamics.size(), options.frame());
        double dynamic = new ArrayList<>(dynamics).get((int) frame);
        List<double[]> slices = new ArrayList<>();
        for (double[] image : images) if (image[DYNAMIC] == dynamic) slices.add(image);
        slices.sort(Comparator.comparingDouble(image -> image[SLICE]));
        if (images.stream()
                        .map(image -> List.of(image[DYNAMIC], image[SLICE]))
                        .distinct()
                        .count()
                != images.size()) {
            throw new VolumeException(
                    par,
                    "lists several images of one slice in one dynamic (diffusion directions, ASL labels, ...);"
                            + " only PAR/REC files of one image per slice and dynamic are read");
        }
        double[] first = slices.get(0);
        for (double[] image : images) {
            for (int column : new int[] {BITS, RECON_X, RECON_Y, THICKNESS, GAP, SPACING_X, SPACING_Y}) {
                if (image[column] != first[column]) {
                    throw new VolumeException(
                            par,
                            "images differ in column " + (column + 1)
                                    + " (bits, size or spacing); only one grid is read");
                }
            }
        }
        if (slices.size() * dynamics.size() != images.size()) {
            throw new VolumeException(par, "dynamics hold unequal numbers of slices; only complete volumes are read");
        }
        int bytes = (int) first[BITS] / 8;
        if (first[BITS] != 8 && first[BITS] != 16) {
            throw new VolumeException(par, "image pixel size is " + first[BITS] + " bits; only 8 and 16 are read");
        }
        VoxelGrid grid = VoxelGrid.checked(
                par,
                (long) first[RECON_X],
                (long) first[RECON_Y],
                slices.size(),
                VoxelType.FLOAT32,
                first[SPACING_X],
                first[SPACING_Y],
                first[THICKNESS] + first[GAP]);
        long sliceVoxels = (long) grid.nx() * grid.ny(), recBytes = VolumeFiles.size(rec);
        for (double[] image : slices) {
            if (image[INDEX] < 0 || (image[INDEX] + 1) * sliceVoxels * bytes > recBytes) {
                throw new VolumeException(
                        rec,
                        "holds " + recBytes + " bytes, too few for image " + (long) image[INDEX] + " that "
                                + par.getFileName() + " places in it (truncated?)");
            }
        }
        VoxelSink sink = VoxelSink.allocate(par, grid, options);
        byte[] stored = new byte[(int) sliceVoxels * bytes];
        try (FileChannel channel = FileChannel.open(rec)) {
            for (int k = 0; k < slices.size(); k++) {
                double[] image = slices.get(k);
                ByteBuffer in = ByteBuffer.wrap(stored).order(ByteOrder.LITTLE_ENDIAN);
                long at = (long) image[INDEX] * stored.length;
                while (in.hasRemaining()) {
                    if (channel.read(in, at + in.position()) < 0)
                        throw new VolumeException(rec, "ends inside image " + (long) image[INDEX]);
                }
                ByteBuffer out = sink.next((int) sliceVoxels * 4);
                for (int n = 0; n < sliceVoxels; n++) {
                    int pv = bytes == 1 ? stored[n] & 0xFF : in.getShort(2 * n) & 0xFFFF;
                    out.putFloat(4 * n, (float) (pv * image[SLOPE] + image[INTERCEPT]));
                }
            }
        } catch (IOException e) {
            throw VolumeFiles.failure(rec, e);
        }
        return sink.build(1, 0);
    }

    private static List<String> lines(Path par) throws VolumeException {
        long size = VolumeFiles.size(par);
        if (size > MAX_PAR_BYTES) throw new VolumeException(par, "is " + size + " bytes, too long for a PAR file");
        try {
            return Files.readAllLines(par, StandardCharsets.ISO_8859_1);
        } catch (IOException e) {
            throw VolumeFiles.failure(par, e);
        }
    }

    /** The value of general information line {@code .  key ... : value}, or null when the PAR has none. */
    private static String declared(List<String> lines, String key) {
        for (String line : lines) {
            String t = line.trim();
            if (t.startsWith(".") && t.substring(1).trim().startsWith(key) && t.contains(":")) {
                return t.substring(t.indexOf(':') + 1).trim();
            }
        }
        return null;
    }

    /** The image lines of the PAR: every line that is neither a comment ({@code #}) nor general information ({@code .}). */
    private static List<double[]> images(Path par, List<String> lines) throws VolumeException {
        List<double[]> images = new ArrayList<>();
        for (int n = 0; n < lines.size(); n++) {
            String line = lines.get(n).trim();
            if (line.isEmpty() || line.startsWith("#") || line.startsWith(".")) continue;
            String[] words = line.split("\\s+");
            if (words.length < COLUMNS) {
                throw new VolumeException(
                        par,
                        "line " + (n + 1) + " holds " + words.length + " values, fewer than the " + COLUMNS
                                + " of a PAR image line");
            }
            double[] image = new double[COLUMNS];
            for (int c = 0; c < COLUMNS; c++) {
                try {
                    image[c] = Double.parseDouble(words[c]);
                } catch (NumberFormatException e) {
                    throw new VolumeException(
                            par,
                            "line " + (n + 1) + " holds '" + words[c] + "' in column " + (c + 1) + ", not a number");
                }
                if (!Double.isFinite(image[c]))
                    throw new VolumeException(par, "line " + (n + 1) + " holds " + words[c] + " in column " + (c + 1));
            }
            images.add(image);
        }
        if (images.isEmpty()) throw new VolumeException(par, "holds no image lines; is it a Philips PAR file?");
        return images;
    }

    /** The file beside {@code path} with extension {@code ext} (as spelled, or lower case), or {@code path} itself. */
    private static Path companion(Path path, String ext, Path named) throws VolumeException {
        String name = path.getFileName().toString();
        String base = name.substring(0, name.length() - 4);
        for (String candidate : new String[] {ext, ext.toLowerCase(java.util.Locale.ROOT)}) {
            Path file = path.resolveSibling(base + "." + candidate);
            if (Files.isRegularFile(file)) return file;
        }
        throw new VolumeException(named, "is half of a PAR/REC pair, but " + base + "." + ext + " is missing");
    }
}
