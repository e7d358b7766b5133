package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.FutureTask;
import java.util.function.Predicate;
import javax.swing.SwingUtilities;

/**
 * Waits, without sleeping, for a {@link VolumeView} to show a frame that meets a condition: it hears every frame
 * shown and every error, and a waiting test is woken by each. Also keeps the frames for tests that look at stages.
 */
final class FrameWatcher {
    private static final long TIMEOUT_MS = 120_000;

    private final VolumeView view;
    final List<ViewFrame> frames = new CopyOnWriteArrayList<>();
    final List<Throwable> errors = new CopyOnWriteArrayList<>();

    private FrameWatcher(VolumeView view) {
        this.view = view;
    }

    /** Starts listening to {@code view}; call on any thread. */
    static FrameWatcher on(VolumeView view) throws Exception {
        FrameWatcher w = new FrameWatcher(view);
        onEdt(() -> {
            view.addFrameListener(f -> w.heard(() -> w.frames.add(f)));
            view.addErrorListener(e -> w.heard(() -> w.errors.add(e)));
            return null;
        });
        return w;
    }

    private synchronized void heard(Runnable r) {
        r.run();
        notifyAll();
    }

    /** The final frame of the view's present volume, settings and size, once it is on screen. */
    ViewFrame awaitFinal() throws Exception {
        return await(
                f -> f.stage() == FrameStage.FINAL
                        && f.volume() == view.volume()
                        && f.settings()
                                .equals(view.settings().toBuilder()
                                        .size(
                                                view.framePanel().getWidth(),
                                                view.framePanel().getHeight())
                                        .build()),
                "the final frame of the view's settings");
    }

    /** The frame on screen once it meets {@code condition} (checked on the EDT). */
    ViewFrame await(Predicate<ViewFrame> condition, String what) throws Exception {
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (true) {
            ViewFrame shown = onEdt(() -> {
                ViewFrame f = view.shownFrame();
                return f != null && condition.test(f) ? f : null;
            });
            if (shown != null) return shown;
            long left = end - System.currentTimeMillis();
            assertTrue(left > 0, "timed out waiting for " + what + "; errors: " + errors);
            synchronized (this) {
                wait(Math.min(left, 500)); // woken by the next frame; the bound re-checks a frame that came in between
            }
        }
    }

    /** Waits until an error was reported. */
    Throwable awaitError() throws Exception {
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        synchronized (this) {
            while (errors.isEmpty()) {
                long left = end - System.currentTimeMillis();
                assertTrue(left > 0, "timed out waiting for an error");
                wait(left);
            }
        }
        return errors.get(0);
    }

    static <T> T onEdt(java.util.concurrent.Callable<T> call) throws Exception {
        FutureTask<T> task = new FutureTask<>(call);
        SwingUtilities.invokeAndWait(task);
        return task.get();
    }
}
