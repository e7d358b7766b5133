package tiger.bench;

import java.lang.management.BufferPoolMXBean;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import tiger.volume.Volume;
import tiger.volume.io.Volumes;

/**
 * Loading (issue 3): the 189 MB bunny slice series (gzip) and the 123 MB VHF DICOM head read with
 * {@link Volumes#read}, against reading the same files with {@code zcat} or {@code cat} into {@code /dev/null} in
 * the same run, and the peak Java heap and direct memory during the load against the voxel bytes. Goals: within
 * 1.5× of {@code cat}, peak heap under 1.5× the voxel bytes. Files come from the page cache after the first read,
 * so every arm is read once before it is timed.
 */
final class LoadStudy implements Study {
    @Override
    public String name() {
        return "loading";
    }

    @Override
    public String title() {
        return "Loading: time and memory against cat";
    }

    @Override
    public void run(BenchRun run, StudyReport report) throws Exception {
        int repetitions = run.profile().quick() ? 1 : 3;
        Table table = new Table(
                "dataset",
                "files",
                "bytes_read",
                "voxel_bytes",
                "tiger_ms",
                "alloc_ms",
                "tool",
                "tool_ms",
                "ratio",
                "peak_heap_bytes",
                "heap_ratio");
        Table summary =
                new Table("dataset", "Tiger ms", "fresh memory alone ms", "cat ms", "ratio", "peak heap / voxels");
        List<String> missing = new ArrayList<>();
        for (String name : List.of("vhf_head_ct", "bunny_ct")) {
            BenchDatasets.Source source = run.datasets().source(name);
            Path path = run.datasets().path(name);
            List<Path> files = files(path);
            if (files.isEmpty()) {
                missing.add(name);
                continue;
            }
            boolean gzip = files.get(0).toString().endsWith(".gz");
            String tool = gzip ? "zcat" : "cat";
            long bytesRead = 0;
            for (Path f : files) bytesRead += Files.size(f);
            timeTool(tool, files); // warm the page cache
            Volumes.read(path, source.options());
            double[] tigerMs = new double[repetitions],
                    toolMs = new double[repetitions],
                    allocMs = new double[repetitions];
            long peakHeap = 0, voxelBytes = 0;
            for (int r = 0; r < repetitions; r++) {
                toolMs[r] = timeTool(tool, files);
                System.gc();
                resetPeaks();
                long heapBefore = heapUsed();
                long t0 = System.nanoTime();
                Volume v = Volumes.read(path, source.options());
                tigerMs[r] = (System.nanoTime() - t0) / 1e6;
                peakHeap = Math.max(peakHeap, peakHeap() - heapBefore);
                voxelBytes = v.byteCount();
                allocMs[r] = timeAllocation(voxelBytes);
            }
            double tiger = Spread.of(tigerMs).median(), cat = Spread.of(toolMs).median();
            double alloc = Spread.of(allocMs).median();
            double ratio = tiger / cat, heapRatio = (double) peakHeap / voxelBytes;
            table.row(
                    name,
                    files.size(),
                    bytesRead,
                    voxelBytes,
                    fmt(tiger),
                    fmt(alloc),
                    tool,
                    fmt(cat),
                    fmt(ratio),
                    peakHeap,
                    fmt(heapRatio));
            summary.row(name, fmt(tiger), fmt(alloc), fmt(cat) + " (" + tool + ")", fmt(ratio), fmt(heapRatio));
            report.check(
                    name + " loads within 1.5x of " + tool, ratio <= 1.5, String.format(Locale.ROOT, "%.2fx", ratio));
            report.check(
                    name + " peak heap under 1.5x the voxel bytes",
                    heapRatio < 1.5,
                    String.format(Locale.ROOT, "%.2fx", heapRatio));
        }
        report.heading(title());
        report.paragraph(
                "Each arm read once to warm the page cache, then " + repetitions + " timed repetition(s), medians. "
                        + "Peak heap: the growth of the heap pools' peak usage over the load (the voxels themselves live in one "
                        + "direct buffer, outside the heap; direct memory in use after the load: " + directBytes()
                        + " bytes). Fresh memory: the time to allocate (and so fault in) a direct buffer of the voxel bytes "
                        + "alone, which every load pays and cat does not (it reuses one small buffer).");
        if (!missing.isEmpty()) report.paragraph("Skipped (not in the shared datasets): " + String.join(", ", missing));
        report.csv("results.csv", table).table(table).summary(summary);
    }

    /** The files a dataset reads: a folder's files, or a slice pattern's matches. */
    private static List<Path> files(Path path) throws java.io.IOException {
        Path dir = path.toString().contains("%") ? path.getParent() : path;
        if (!Files.isDirectory(dir)) return List.of();
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(Files::isRegularFile)
                    .filter(p -> !p.getFileName().toString().endsWith(".png"))
                    .sorted()
                    .toList();
        }
    }

    /** Milliseconds for {@code tool files... > /dev/null}. */
    private static double timeTool(String tool, List<Path> files) throws Exception {
        List<String> cmd = new ArrayList<>();
        cmd.add(tool);
        for (Path f : files) cmd.add(f.toString());
        long t0 = System.nanoTime();
        Process p = new ProcessBuilder(cmd)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(ProcessBuilder.Redirect.INHERIT)
                .start();
        if (p.waitFor() != 0)
            throw new IllegalStateException(tool + " failed on " + files.get(0).getParent());
        return (System.nanoTime() - t0) / 1e6;
    }

    /** Milliseconds to allocate a direct buffer of {@code bytes}: zeroing it faults in every page. */
    private static double timeAllocation(long bytes) {
        System.gc();
        long t0 = System.nanoTime();
        ByteBuffer buffer = ByteBuffer.allocateDirect(Math.toIntExact(bytes));
        double ms = (System.nanoTime() - t0) / 1e6;
        if (buffer.capacity() != bytes) throw new IllegalStateException("allocated " + buffer.capacity());
        return ms;
    }

    private static void resetPeaks() {
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) pool.resetPeakUsage();
        }
    }

    private static long peakHeap() {
        long sum = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) sum += pool.getPeakUsage().getUsed();
        }
        return sum;
    }

    private static long heapUsed() {
        return ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
    }

    private static long directBytes() {
        for (BufferPoolMXBean b : ManagementFactory.getPlatformMXBeans(BufferPoolMXBean.class)) {
            if (b.getName().equals("direct")) return b.getMemoryUsed();
        }
        return -1;
    }

    private static String fmt(double x) {
        return String.format(Locale.ROOT, "%.2f", x);
    }
}
