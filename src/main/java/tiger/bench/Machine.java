package tiger.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.time.temporal.ChronoUnit;
import java.util.List;
import tiger.core.GLInfo;

/**
 * The machine a run measured, as a report must state it for its numbers to mean anything: GL route, driver and
 * renderer (on llvmpipe the "GPU" is the CPU), CPU model and cores, JVM, OS, date, and the load average, since
 * other processes on the same cores slow frames down.
 *
 * @param llvmpipeThreads {@code LP_NUM_THREADS} if set (llvmpipe's rasterizer threads; default one per core)
 */
public record Machine(String gl, String cpu, int cores, String jvm, String os, String date, String llvmpipeThreads) {

    public static Machine detect(GLInfo info) {
        return new Machine(
                info.describe(),
                cpuModel(),
                Runtime.getRuntime().availableProcessors(),
                System.getProperty("java.vm.name") + " " + System.getProperty("java.runtime.version"),
                System.getProperty("os.name") + " " + System.getProperty("os.version") + " "
                        + System.getProperty("os.arch"),
                ZonedDateTime.now().truncatedTo(ChronoUnit.SECONDS).format(DateTimeFormatter.ISO_OFFSET_DATE_TIME),
                System.getenv().getOrDefault("LP_NUM_THREADS", "unset"));
    }

    /** The 1, 5 and 15 minute load averages from {@code /proc/loadavg}, or "unknown" off Linux. */
    public static String loadAverage() {
        try {
            String[] fields = Files.readString(Path.of("/proc/loadavg")).trim().split("\\s+");
            return fields[0] + " " + fields[1] + " " + fields[2];
        } catch (IOException | ArrayIndexOutOfBoundsException e) {
            return "unknown";
        }
    }

    private static String cpuModel() {
        try {
            List<String> lines = Files.readAllLines(Path.of("/proc/cpuinfo"));
            return lines.stream()
                    .filter(l -> l.startsWith("model name"))
                    .map(l -> l.substring(l.indexOf(':') + 1).trim())
                    .findFirst()
                    .orElse("unknown");
        } catch (IOException e) {
            return System.getProperty("os.arch") + " (no /proc/cpuinfo)";
        }
    }

    public Table table() {
        return new Table("item", "value")
                .row("GL", gl)
                .row("CPU", cpu + ", " + cores + " cores")
                .row("llvmpipe threads (LP_NUM_THREADS)", llvmpipeThreads)
                .row("JVM", jvm)
                .row("OS", os)
                .row("date", date);
    }
}
