package tiger.ui;

import com.jogamp.opengl.GL3ES3;
import java.util.Objects;
import tiger.core.OffscreenContext;
import tiger.render.RenderSettings;

/**
 * A {@link VolumeView}'s render thread: it owns an {@link OffscreenContext} and renders the latest
 * {@link FrameRequest} posted, each frame read back into an image handed to a {@link Listener}. Posting never
 * waits: a request replaces one not yet started, and the frame in flight is finished, then shown with the settings
 * it was rendered with (never as another request's picture).
 * <p>
 * Progressive (docs/rendering.md section 9): a request that follows the previous one as an interaction does
 * ({@link FrameRequest#isInteractionAfter}) is first rendered cheaply to the {@link FrameBudget}; when no newer
 * request is waiting after it, a refining stage and then the final one-shot image follow, and a request posted in
 * between abandons the stages not yet started. Off, every request renders its final image only.
 */
final class FrameLoop {
    /** Hears the loop, on its thread. */
    interface Listener {
        /** A frame to show; the loop starts the next frame once this returns, so it may wait for the screen. */
        void shown(ViewFrame frame);

        /** A frame (or the context) failed; called once per new message, not for every frame that fails alike. */
        void failed(Throwable error);
    }

    private final Listener listener;
    private final VolumeScene scene = new VolumeScene();
    private volatile boolean progressive;
    private volatile FrameBudget budget;
    private FrameRequest pending;
    private boolean closed;
    private String lastError;

    /** Starts the thread, which creates its context. */
    FrameLoop(Listener listener, boolean progressive, double budgetMs) {
        this.listener = Objects.requireNonNull(listener);
        this.progressive = progressive;
        this.budget = new FrameBudget(budgetMs);
        Thread owner = new Thread(this::run, "tiger-view");
        owner.setDaemon(true);
        owner.start();
    }

    Listener listener() {
        return listener;
    }

    void setProgressive(boolean on) {
        progressive = on;
    }

    void setBudget(double ms) {
        budget = new FrameBudget(ms);
    }

    /** Asks for {@code r}, replacing a request not yet started; returns at once. */
    synchronized void post(FrameRequest r) {
        pending = r;
        notifyAll();
    }

    /** Stops after the frame in flight and frees the GL objects and the context, on the loop's thread; returns at once. */
    synchronized void close() {
        closed = true;
        notifyAll();
    }

    private synchronized FrameRequest take() throws InterruptedException {
        while (pending == null && !closed) wait();
        FrameRequest r = closed ? null : pending;
        pending = null;
        return r;
    }

    private synchronized boolean superseded() {
        return pending != null || closed;
    }

    private void run() {
        try (OffscreenContext context = OffscreenContext.create()) {
            context.run(gl -> {
                try {
                    loop(gl);
                } finally {
                    scene.dispose(gl);
                }
                return null;
            });
        } catch (Exception | LinkageError e) {
            report(e);
        }
    }

    private void loop(GL3ES3 gl) throws InterruptedException {
        FrameRequest previous = null, lastFinal = null;
        for (FrameRequest r; (r = take()) != null; previous = r) {
            if (r.equals(lastFinal)) continue; // already on screen
            try {
                FrameBudget b = budget;
                RenderSettings full = r.settings();
                if (progressive && r.isInteractionAfter(previous)) {
                    RenderSettings cheap = b.interactive(full);
                    if (!cheap.equals(full)) {
                        show(gl, r, FrameStage.INTERACTIVE, cheap, b);
                        if (superseded()) continue;
                        RenderSettings better = b.refining(full, cheap);
                        if (better != null) {
                            show(gl, r, FrameStage.REFINING, better, b);
                            if (superseded()) continue;
                        }
                    }
                }
                show(gl, r, FrameStage.FINAL, full, b);
                lastFinal = r;
            } catch (RuntimeException e) {
                scene.invalidate();
                lastFinal = null;
                report(e);
            }
        }
    }

    private void show(GL3ES3 gl, FrameRequest r, FrameStage stage, RenderSettings rendered, FrameBudget b) {
        long t0 = System.nanoTime();
        java.awt.image.BufferedImage image = scene.render(gl, r, rendered);
        double ms = (System.nanoTime() - t0) / 1e6;
        b.measured(rendered, ms);
        lastError = null;
        listener.shown(new ViewFrame(image, r.volume(), r.model(), r.settings(), rendered, stage, ms));
    }

    private void report(Throwable e) {
        String message = String.valueOf(e.getMessage());
        if (message.equals(lastError)) return;
        lastError = message;
        listener.failed(e);
    }
}
