package tiger.bench;

import java.lang.management.BufferPoolMXBean;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import tiger.volume.StoredRange;
import tiger.volume.Volume;
import tiger.volume.io.Volumes;

/**
 * Loading (issues 3 and 13): the 189 MB bunny slice series (gzip) and the 61 MB VHF DICOM head read with
 * {@link Volumes#read}, against reading the same files with {@code zcat} or {@code cat} into {@code /dev/null}, and
 * the peak Java heap during the load against the voxel bytes. Goals: within 1.5× of {@code cat}, peak heap under
 * 1.5× the voxel bytes.
 *
 * <p>Both arms read warm files: each is run once (quick) or twice first (the page cache, and the JIT for the load),
 * then in rounds of one run each, the order reversed every other round ({@link RoundOrder}), so that the two see
 * the same cache and the same machine. The check takes the median of the rounds' ratios: a round's two runs lie
 * seconds apart, so others' load slows both alike. Beside them, two parts of the load timed alone explain where its
 * time goes: allocating the voxels' fresh memory, which {@code cat} never does (it reuses one small buffer), and the
 * range scan on one thread.
 */
final class LoadStudy implements Study {
    /** Runs of each arm before the timed rounds, quick and full. */
    private static final int WARM_UP_QUICK = 1, WARM_UP_FULL = 2;
    /** Wall time after which no new round of a dataset starts, quick and full, and the rounds' bounds. */
    private static final double QUICK_BUDGET_MS = 3000, FULL_BUDGET_MS = 20000;

    private static final int MIN_ROUNDS_QUICK = 1, MIN_ROUNDS_FULL = 3, MAX_ROUNDS = 15;
    /** glibc's tunables variable, and the tunable in it for huge pages behind large allocations (an environment's choice; ./tiger does not set it). */
    private static final String TUNABLES = "GLIBC_TUNABLES", HUGE_PAGES = "glibc.malloc.hugetlb=1";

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
        boolean quick = run.profile().quick();
        String loadBefore = Machine.loadAverage();
        Table table = new Table(
                "dataset",
                "files",
                "bytes_read",
                "voxel_bytes",
                "rounds",
                "tiger_ms",
                "tiger_q1_ms",
                "tiger_q3_ms",
                "tool",
                "tool_ms",
                "tool_q1_ms",
                "tool_q3_ms",
                "ratio",
                "ratio_q1",
                "ratio_q3",
                "alloc_ms",
                "scan_ms",
                "peak_heap_bytes",
                "heap_ratio");
        Table summary = new Table(
                "dataset",
                "rounds",
                "Tiger ms",
                "cat ms",
                "ratio [IQR]",
                "fresh memory alone ms",
                "range scan alone ms",
                "peak heap / voxels");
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
            Rounds m = measure(path, source, tool, files, quick);
            Spread tiger = Spread.of(m.tigerMs()), cat = Spread.of(m.toolMs()), ratio = Spread.of(m.ratios());
            double alloc = Spread.of(m.allocMs()).median(),
                    scan = Spread.of(m.scanMs()).median();
            int rounds = m.ratios().length;
            long peakHeap = m.peakHeap(), voxelBytes = m.voxelBytes();
            double heapRatio = (double) peakHeap / voxelBytes;
            table.row(
                    name,
                    files.size(),
                    bytesRead,
                    voxelBytes,
                    rounds,
                    fmt(tiger.median()),
                    fmt(tiger.q1()),
                    fmt(tiger.q3()),
                    tool,
                    fmt(cat.median()),
                    fmt(cat.q1()),
                    fmt(cat.q3()),
                    fmt(ratio.median()),
                    fmt(ratio.q1()),
                    fmt(ratio.q3()),
                    fmt(alloc),
                    fmt(scan),
                    peakHeap,
                    fmt(heapRatio));
            summary.row(
                    name,
                    rounds,
                    tiger.describe(1),
                    cat.describe(1) + " (" + tool + ")",
                    ratio.describe(2),
                    fmt(alloc),
                    fmt(scan),
                    fmt(heapRatio));
            report.check(
                    name + " loads within 1.5x of " + tool,
                    ratio.median() <= 1.5,
                    String.format(
                            Locale.ROOT,
                            "%.2fx, the median of %d rounds' ratios (IQR %.2f-%.2f)",
                            ratio.median(),
                            rounds,
                            ratio.q1(),
                            ratio.q3()));
            report.check(
                    name + " peak heap under 1.5x the voxel bytes",
                    heapRatio < 1.5,
                    String.format(Locale.ROOT, "%.2fx", heapRatio));
        }
        report.heading(title());
        report.paragraph("Each arm run " + (quick ? WARM_UP_QUICK : WARM_UP_FULL)
                + " time(s) to warm the page cache and the JIT, then timed in rounds of "
                + "one run each, the order reversed every other round; medians with the interquartile range, and the "
                + "median of the rounds' ratios. Load average " + loadBefore + " before, " + Machine.loadAverage()
                + " after, on " + Runtime.getRuntime().availableProcessors() + " cores. Huge pages for native memory "
                + "(GLIBC_TUNABLES=glibc.malloc.hugetlb=1 in the environment; ./tiger does not set it) for the load: "
                + (hugePages() ? "on" : "off") + "; cat and zcat run without them, as a shell runs them.");
        report.paragraph("Peak heap: the growth of the heap pools' peak usage over the load (the voxels themselves "
                + "live in one direct buffer, outside the heap; direct memory in use after the load: " + directBytes()
                + " bytes; G1 counts its young generation by whole regions, so growth under one region reads 0). "
                + "Fresh memory alone: the time to allocate (and so fault in and zero) a direct buffer of the voxel "
                + "bytes, which every load pays and cat does not. Range scan alone: the stored range of the loaded "
                + "voxels on one thread, which the load does file by file on its reading threads.");
        if (!missing.isEmpty()) report.paragraph("Skipped (not in the shared datasets): " + String.join(", ", missing));
        report.csv("results.csv", table).table(table).summary(summary);
    }

    /**
     * One dataset's timed rounds, each array one entry a round.
     * @param peakHeap   the largest growth of the heap over a load
     * @param voxelBytes the volume's bytes
     */
    private record Rounds(
            double[] tigerMs,
            double[] toolMs,
            double[] ratios,
            double[] allocMs,
            double[] scanMs,
            long peakHeap,
            long voxelBytes) {}

    /** Warms both arms, then times rounds of {@code tool} and the load until the budget has passed. */
    private static Rounds measure(Path path, BenchDatasets.Source source, String tool, List<Path> files, boolean quick)
            throws Exception {
        for (int w = 0; w < (quick ? WARM_UP_QUICK : WARM_UP_FULL); w++) {
            timeTool(tool, files);
            Volumes.read(path, source.options());
        }
        double[] tigerMs = new double[MAX_ROUNDS],
                toolMs = new double[MAX_ROUNDS],
                allocMs = new double[MAX_ROUNDS],
                scanMs = new double[MAX_ROUNDS];
        long peakHeap = 0, voxelBytes = 0;
        int minRounds = quick ? MIN_ROUNDS_QUICK : MIN_ROUNDS_FULL, rounds = 0;
        double budgetMs = quick ? QUICK_BUDGET_MS : FULL_BUDGET_MS;
        long start = System.nanoTime();
        while (rounds < MAX_ROUNDS && (rounds < minRounds || (System.nanoTime() - start) / 1e6 < budgetMs)) {
            for (int arm : RoundOrder.of(rounds, 2)) {
                System.gc();
                if (arm == 0) {
                    toolMs[rounds] = timeTool(tool, files);
                    continue;
                }
                resetPeaks();
                long heapBefore = heapUsed();
                long t0 = System.nanoTime();
                Volume v = Volumes.read(path, source.options());
                tigerMs[rounds] = (System.nanoTime() - t0) / 1e6;
                peakHeap = Math.max(peakHeap, peakHeap() - heapBefore);
                voxelBytes = v.byteCount();
                scanMs[rounds] = timeScan(v);
            }
            allocMs[rounds] = timeAllocation(voxelBytes);
            rounds++;
        }
        double[] ratios = new double[rounds];
        for (int r = 0; r < rounds; r++) ratios[r] = tigerMs[r] / toolMs[r];
        return new Rounds(
                Arrays.copyOf(tigerMs, rounds),
                Arrays.copyOf(toolMs, rounds),
                ratios,
                Arrays.copyOf(allocMs, rounds),
                Arrays.copyOf(scanMs, rounds),
                peakHeap,
                voxelBytes);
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

    /**
     * Milliseconds for {@code tool files... > /dev/null}, the tool run as a shell runs it: without the huge-page
     * tunable that ./tiger gives the JVM, which made cat itself twice as fast here (it would otherwise inherit it).
     */
    private static double timeTool(String tool, List<Path> files) throws Exception {
        List<String> cmd = new ArrayList<>();
        cmd.add(tool);
        for (Path f : files) cmd.add(f.toString());
        ProcessBuilder builder = new ProcessBuilder(cmd)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(ProcessBuilder.Redirect.INHERIT);
        String others = Stream.of(
                        builder.environment().getOrDefault(TUNABLES, "").split(":"))
                .filter(t -> !t.isEmpty() && !t.equals(HUGE_PAGES))
                .collect(Collectors.joining(":"));
        if (others.isEmpty()) builder.environment().remove(TUNABLES);
        else builder.environment().put(TUNABLES, others);
        long t0 = System.nanoTime();
        Process p = builder.start();
        if (p.waitFor() != 0)
            throw new IllegalStateException(tool + " failed on " + files.get(0).getParent());
        return (System.nanoTime() - t0) / 1e6;
    }

    /** Milliseconds to scan the volume's stored range on this thread, as the reader does file by file. */
    private static double timeScan(Volume v) {
        long t0 = System.nanoTime();
        StoredRange range = StoredRange.scan(v.data(), v.type(), 0, v.voxelCount());
        double ms = (System.nanoTime() - t0) / 1e6;
        if (!(range.lo() <= range.hi())) throw new IllegalStateException("no range scanned");
        return ms;
    }

    /** Whether glibc is asked to back this JVM's large allocations with transparent huge pages. */
    private static boolean hugePages() {
        return List.of(System.getenv().getOrDefault(TUNABLES, "").split(":")).contains(HUGE_PAGES);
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
