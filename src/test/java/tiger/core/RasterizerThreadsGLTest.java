package tiger.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * A new context's rasterizer threads, and the thread rendering with it, yield to the rest of the process. The GL
 * thread is new with every context, so its niceness always shows that the lowering ran.
 */
@Tag("gl")
class RasterizerThreadsGLTest {
    @Test
    void aNewContextsRasterizerThreadsAndItsGlThreadAreLowered() throws IOException {
        assumeTrue(Files.isDirectory(Path.of("/proc/self/task")), "needs Linux's /proc");
        String caller = selfTask();
        RasterizerThreads before = RasterizerThreads.snapshot();
        // an earlier view may have lowered them: they keep what they have
        Map<String, Integer> earlier = new HashMap<>();
        for (String task : before.rasterizerTasksSeen()) earlier.put(task, niceness(task));
        try (OffscreenContext context = OffscreenContext.create()) {
            assumeTrue(context.info().renderer().contains("llvmpipe"), "needs Mesa's llvmpipe, not " + context.info());
            String glThread = context.call(gl -> {
                before.lowerNew();
                return selfTask();
            });
            // the threads this context started; none where an earlier context of the process started them for its
            // screen (EGL's one display: Mesa shares them), which are left as they are
            Set<String> started = new HashSet<>(RasterizerThreads.rasterizerTasks());
            started.removeAll(before.rasterizerTasksSeen());
            for (String task : started) {
                assertEquals(RasterizerThreads.NICENESS, niceness(task), "llvmpipe task " + task);
            }
            for (var task : earlier.entrySet()) {
                if (!Files.exists(Path.of("/proc/self/task", task.getKey()))) continue; // its context closed since
                assertEquals(
                        task.getValue(),
                        niceness(task.getKey()),
                        "llvmpipe task " + task.getKey() + ", started before");
            }
            assertEquals(RasterizerThreads.NICENESS, niceness(glThread), "the GL thread");
            assertEquals(0, niceness(caller), "the thread that asked is left as it was");
        }
    }

    private static String selfTask() throws IOException {
        return Files.readSymbolicLink(Path.of("/proc/thread-self"))
                .getFileName()
                .toString();
    }

    /** Field 19 of the task's stat line; the fields after the command name, which may hold spaces, start at 3. */
    private static int niceness(String task) throws IOException {
        String stat = Files.readString(Path.of("/proc/self/task", task, "stat"));
        String[] fields = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
        return Integer.parseInt(fields[19 - 3]);
    }
}
