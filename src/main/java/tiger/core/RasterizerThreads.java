package tiger.core;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * Lowers the scheduling priority of the threads Mesa's CPU rasterizer (llvmpipe) starts for a new OpenGL context,
 * and of the thread that renders with it, so that on a machine without a GPU the Swing event thread and the X
 * server that shows its paints get the processor first. Without it the rasterizer's threads, one per core, stretched
 * each paint of a TF drag: the event thread's longest stall had medians of 26-27 ms on the engine and the bunny;
 * with the rasterizer's threads at a niceness of 8 it was 10.5-12.8 ms on the bunny (two drags, the development
 * machine, 2 cores; the engine's stayed at 21-27 ms until its drags ran with the JIT's work done). The frames
 * take the processor the interface leaves. Linux only (it reads {@code /proc/self/task} and runs {@code renice});
 * elsewhere, or where that fails, it does nothing: a GPU's driver leaves the processor to the interface anyway.
 * Mesa starts the rasterizer's threads once per screen: each context of a view under X has its own, while on EGL's
 * surfaceless display the process's first context starts them, and a later context leaves them as they are.
 */
public final class RasterizerThreads {
    private static final Logger LOG = Logger.getLogger(RasterizerThreads.class.getName());
    private static final Path TASKS = Path.of("/proc/self/task");
    /** A niceness of 5: a weight of 335 against the event thread's 1024, yet the frames keep what is left over. */
    static final int NICENESS = 5;

    private final Set<String> before;

    private RasterizerThreads(Set<String> before) {
        this.before = before;
    }

    /** {@return the rasterizer threads there are now, to tell a new context's from them} */
    public static RasterizerThreads snapshot() {
        return new RasterizerThreads(rasterizerTasks());
    }

    /** {@return the ids of the rasterizer threads there were at the snapshot} */
    Set<String> rasterizerTasksSeen() {
        return Set.copyOf(before);
    }

    /**
     * Lowers the priority of the rasterizer threads started since {@link #snapshot} and of the calling thread, which
     * threads it starts later inherit, where the process has llvmpipe's threads at all. Call on the thread that
     * created the context, once it is created.
     */
    public void lowerNew() {
        Set<String> now = rasterizerTasks();
        if (now.isEmpty()) return; // no CPU rasterizer in this process: nothing competes with the event thread
        List<String> ids = new ArrayList<>();
        for (String id : now) {
            if (!before.contains(id)) ids.add(id);
        }
        try {
            ids.add(Files.readSymbolicLink(Path.of("/proc/thread-self"))
                    .getFileName()
                    .toString());
            List<String> command = new ArrayList<>(List.of("renice", "-n", String.valueOf(NICENESS), "-p"));
            command.addAll(ids);
            Process p = new ProcessBuilder(command)
                    .redirectErrorStream(true)
                    .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                    .start();
            if (!p.waitFor(2, TimeUnit.SECONDS)) p.destroyForcibly();
        } catch (IOException | UnsupportedOperationException e) {
            LOG.log(Level.FINE, "rendering keeps the interface's priority: " + e.getMessage(), e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** The ids of this process's threads that Mesa named for llvmpipe; none where there is no {@code /proc}. */
    static Set<String> rasterizerTasks() {
        Set<String> ids = new HashSet<>();
        if (!Files.isDirectory(TASKS)) return ids;
        try (DirectoryStream<Path> tasks = Files.newDirectoryStream(TASKS)) {
            for (Path task : tasks) {
                try {
                    if (Files.readString(task.resolve("comm")).startsWith("llvmpipe-")) {
                        ids.add(task.getFileName().toString());
                    }
                } catch (IOException gone) {
                    // the thread ended while we looked
                }
            }
        } catch (IOException e) {
            LOG.log(Level.FINE, "cannot list the process's threads: " + e.getMessage(), e);
        }
        return ids;
    }
}
