package tiger.ui;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.util.Objects;
import tiger.core.OffscreenContext;
import tiger.core.RasterizerThreads;
import tiger.render.RenderSettings;

/**
 * A {@link VolumeView}'s render thread: it owns an {@link OffscreenContext} and renders the latest
 * {@link FrameRequest} posted, each frame read back into an image handed to a {@link Listener}. Posting never
 * waits: a request replaces one not yet started, and the frame in flight is finished, then shown with the settings
 * it was rendered with (never as another request's picture), or, when it is a final frame still in bands,
 * abandoned unseen.
 * <p>
 * Progressive (docs/rendering.md section 9): a request that follows the previous one as an interaction does
 * ({@link FrameRequest#isInteractionAfter}) is first rendered cheaply to the {@link FrameBudget} (the first such
 * frame after a final one to a share of it: {@link FrameBudget#firstInteractive}), unless the input
 * has rested (no newer request came in {@link #QUIET_INTERVALS} of the input's own interval between requests, nor
 * in {@link #MIN_QUIET_NS}); a request of a drag's stream of input waits out that quiet time before it is rendered,
 * so the drag's last goes to its final frame without an interactive frame of its own. Then, when no newer request is waiting,
 * the final one-shot image follows in bands of about one budget each, and a request posted meanwhile abandons it
 * at the next band; only where the final frame is far off ({@link FrameBudget#refining}) a refining stage comes
 * first. Every other request renders its final image in bands. Off, every request renders its final image whole.
 * <p>
 * A streamed store just opened is first shown cheaply too, as an interaction is: its final frame waits for bricks.
 * A streamed store's frame that lacked bricks still on their way is shown as {@link FrameStage#REFINING} and
 * rendered again, after a pause of {@link #REFINE_PAUSE_MS} for the loaders (cut short by a newer request), until a
 * frame lacks none: that one is the final image of its settings (docs/rendering.md section 9).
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
    private long pendingAt; // System.nanoTime when posted
    private double postIntervalNs = Double.NaN; // smoothed, between requests of one stream of input
    private boolean streaming; // whether the pending request came within a stream of input (STREAM_GAP_NS)
    private boolean closed;
    private String lastError;
    private boolean finalShown; // whether the last frame handed was a final one: render thread only

    /**
     * How many of the input's intervals between requests a request may wait with nothing newer before the input
     * counts as rested: more than one, since events do not come exactly on time.
     */
    static final double QUIET_INTERVALS = 1.5;
    /**
     * A request waits this long at least before the input counts as rested: events that came in a burst (a busy
     * event thread delivers them back to back) say nothing of when the next comes; 60 Hz input comes every 17 ms.
     */
    static final long MIN_QUIET_NS = 20_000_000L;
    /**
     * The pause before a streamed frame is rendered again for the bricks it lacked: it leaves the processor to the
     * loaders, and on a fast GPU bounds how often a frame is rendered while bricks are on their way.
     */
    static final long REFINE_PAUSE_MS = 10;
    /**
     * The longest quiet time a request waits out before it is rendered: input that comes this seldom (two requests
     * 33 ms or more apart) is not a drag's, and each of its requests shows an interactive frame at once.
     */
    static final long MAX_QUIET_WAIT_NS = 50_000_000L;
    /** Requests further apart than this are not one stream of input (a drag's events come every few ms). */
    private static final long STREAM_GAP_NS = 250_000_000L;

    /** A request as taken, with whether the input had rested by then. */
    private record Taken(FrameRequest request, boolean rested) {}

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
        long now = System.nanoTime(), gap = now - pendingAt;
        streaming = pendingAt != 0 && gap < STREAM_GAP_NS;
        if (streaming) {
            postIntervalNs = Double.isNaN(postIntervalNs) ? gap : 0.5 * gap + 0.5 * postIntervalNs;
        }
        pending = r;
        pendingAt = now;
        notifyAll();
    }

    /** Stops after the frame in flight and frees the GL objects and the context, on the loop's thread; returns at once. */
    synchronized void close() {
        closed = true;
        notifyAll();
    }

    /**
     * The pending request, once there is one. A request of a drag's stream of input that has not rested yet waits
     * out the rest of its quiet time first (at most {@link #MAX_QUIET_WAIT_NS}): if nothing newer comes, it is the
     * stream's last and goes to its final frame without an interactive one (which cost the settle a whole
     * interactive frame, a third of the engine's final one); if a newer one comes, that one is taken at once, so a
     * drag's frames wait at most one input interval each.
     */
    private synchronized Taken take() throws InterruptedException {
        while (pending == null && !closed) wait();
        if (closed) return null;
        // NaN until a stream has an interval: such a request never counts as rested, and does not wait
        double quietNs = Math.max(MIN_QUIET_NS, QUIET_INTERVALS * postIntervalNs);
        if (streaming && quietNs <= MAX_QUIET_WAIT_NS) {
            awaitNone(pending, pendingAt + (long) quietNs);
            if (closed) return null;
        }
        long waited = System.nanoTime() - pendingAt;
        Taken t = new Taken(pending, waited > quietNs);
        pending = null;
        return t;
    }

    private synchronized boolean superseded() {
        return pending != null || closed;
    }

    /** Waits {@link #REFINE_PAUSE_MS} unless a newer request comes first; {@return whether none came} */
    private synchronized boolean pauseForBricks() throws InterruptedException {
        return awaitNone(null, System.nanoTime() + REFINE_PAUSE_MS * 1_000_000);
    }

    /**
     * Waits until {@code endNs} (System.nanoTime) while the pending request is still {@code seen} and the loop open;
     * {@return whether it still is}
     */
    private synchronized boolean awaitNone(FrameRequest seen, long endNs) throws InterruptedException {
        for (long left; pending == seen && !closed && (left = endNs - System.nanoTime()) > 0; ) {
            wait(Math.max(1, left / 1_000_000));
        }
        return pending == seen && !closed;
    }

    private void run() {
        RasterizerThreads others = RasterizerThreads.snapshot();
        try (OffscreenContext context = OffscreenContext.create()) {
            context.run(gl -> {
                others.lowerNew(); // on the CPU rasterizer the event thread comes first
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
        for (Taken t; (t = take()) != null; previous = t.request()) {
            FrameRequest r = t.request();
            if (r.equals(lastFinal)) continue; // already on screen
            try {
                FrameBudget b = budget;
                RenderSettings full = r.settings();
                if (!progressive) {
                    do show(gl, r, FrameStage.FINAL, full, b);
                    while (!scene.settled() && pauseForBricks());
                    if (scene.settled()) lastFinal = r;
                    continue;
                }
                // a store just opened: its final frame waits for bricks, so a cheap frame of the coarsest shows it
                // first
                boolean opened = r.store() != null && (previous == null || r.store() != previous.store());
                if (opened || r.isInteractionAfter(previous)) {
                    RenderSettings cheap = finalShown ? b.firstInteractive(full) : b.interactive(full);
                    if ((opened || !t.rested()) && !cheap.equals(full)) {
                        show(gl, r, FrameStage.INTERACTIVE, cheap, b);
                        if (superseded()) continue;
                    }
                    RenderSettings better = b.refining(full);
                    if (better != null && better.width() > cheap.width()) {
                        show(gl, r, FrameStage.REFINING, better, b);
                        if (superseded()) continue;
                    }
                }
                boolean shown = showTiled(gl, r, b);
                while (shown && !scene.settled() && pauseForBricks()) shown = showTiled(gl, r, b);
                if (shown && scene.settled()) lastFinal = r;
            } catch (RuntimeException e) {
                scene.invalidate();
                lastFinal = null;
                report(e);
            }
        }
    }

    /** A frame of {@code r} rendered with {@code rendered}; a final one that lacked bricks is shown as refining. */
    private void show(GL3ES3 gl, FrameRequest r, FrameStage stage, RenderSettings rendered, FrameBudget b) {
        long t0 = System.nanoTime();
        BufferedImage image = scene.render(gl, r, rendered);
        hand(r, stage == FrameStage.FINAL && !scene.settled() ? FrameStage.REFINING : stage, rendered, image, t0, b);
    }

    /**
     * The final frame of {@code r} in bands, shown as refining when it lacked bricks; false when a newer request
     * abandoned it, and nothing was shown.
     */
    private boolean showTiled(GL3ES3 gl, FrameRequest r, FrameBudget b) {
        long t0 = System.nanoTime();
        BufferedImage image = scene.renderTiled(gl, r, b, this::superseded);
        if (image == null) return false;
        hand(r, scene.settled() ? FrameStage.FINAL : FrameStage.REFINING, r.settings(), image, t0, b);
        return true;
    }

    /** Hands a frame begun at {@code t0} to the listener, its time measured into {@code b}. */
    private void hand(
            FrameRequest r, FrameStage stage, RenderSettings rendered, BufferedImage image, long t0, FrameBudget b) {
        double ms = (System.nanoTime() - t0) / 1e6;
        b.measured(rendered, ms);
        finalShown = stage == FrameStage.FINAL;
        lastError = null;
        listener.shown(new ViewFrame(
                image,
                r.volume(),
                r.model(),
                r.settings(),
                rendered,
                stage,
                ms,
                scene.streamState(rendered, r.model())));
    }

    private void report(Throwable e) {
        String message = String.valueOf(e.getMessage());
        if (message.equals(lastError)) return;
        lastError = message;
        listener.failed(e);
    }
}
