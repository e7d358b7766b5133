package tiger.core;

import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import com.jogamp.opengl.GLProfile;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.logging.Logger;

/**
 * A headless GL context on a thread of its own (the GL thread): an FBO-backed {@link GLOffscreenAutoDrawable} on
 * the route {@link GLRoute#detect()} picks. Every GL call goes through {@link #call}, which runs on that thread
 * with the context current; the Effects rendered here draw into their own framebuffers and are read back.
 * {@link #close} is idempotent; the context's methods may be called from any thread.
 */
public final class OffscreenContext implements AutoCloseable {
    private static final Logger LOG = Logger.getLogger(OffscreenContext.class.getName());
    private static final AtomicBoolean LOGGED = new AtomicBoolean();

    private final ExecutorService thread;
    private final GLOffscreenAutoDrawable drawable;
    private final GLInfo info;
    private volatile boolean closed;

    private OffscreenContext(GLRoute route) {
        thread = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "tiger-gl");
            t.setDaemon(true);
            return t;
        });
        try {
            drawable = submit(() -> {
                GLProfile profile = route.profile();
                GLCapabilities caps = new GLCapabilities(profile);
                caps.setOnscreen(false);
                caps.setFBO(true);
                GLOffscreenAutoDrawable d =
                        GLDrawableFactory.getFactory(profile).createOffscreenAutoDrawable(null, caps, null, 16, 16);
                d.display(); // realizes the drawable and creates its context
                if (d.getContext().makeCurrent() == GLContext.CONTEXT_NOT_CURRENT) {
                    d.destroy();
                    throw new IllegalStateException("could not make the offscreen " + route + " context current");
                }
                return d;
            });
            info = submit(() -> GLInfo.query(route, drawable.getGL()));
        } catch (RuntimeException e) {
            thread.shutdownNow();
            throw new GLContextException("could not create an offscreen " + route + " context: " + e.getMessage(), e);
        }
        if (LOGGED.compareAndSet(false, true)) LOG.info("OpenGL " + info.describe());
    }

    /**
     * Creates a context on the route this process can use (see {@link GLRoute#detect()}).
     * @return the context; close it
     * @throws GLContextException when no context can be made on that route (JOGL's exception is the cause)
     */
    public static OffscreenContext create() {
        return new OffscreenContext(GLRoute.detect());
    }

    /** {@return the route, version and renderer of this context} */
    public GLInfo info() {
        return info;
    }

    /**
     * Runs {@code work} on the GL thread and waits for it. Unchecked exceptions thrown there are rethrown here as they
     * are; a checked one arrives as the cause of a {@link GLContextException}.
     * @param <T> the result's type
     * @param work what to run
     * @return what {@code work} returned
     * @throws IllegalStateException once the context is closed
     */
    public <T> T call(GLCall<T> work) {
        if (closed) throw new IllegalStateException("context is closed");
        return submit(() -> work.call(drawable.getGL().getGL3ES3()));
    }

    /**
     * Like {@link #call} for work with no result.
     * @param work what to run
     */
    public void run(GLCall<?> work) {
        call(work);
    }

    private <T> T submit(java.util.concurrent.Callable<T> work) {
        Future<T> f = thread.submit(work);
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new GLContextException("interrupted while waiting for the GL thread", e);
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException) throw (RuntimeException) cause;
            if (cause instanceof Error) throw (Error) cause;
            throw new GLContextException("GL work failed: " + cause, cause);
        }
    }

    /**
     * Destroys the context; a second call does nothing. Resources still alive in it die with it; owners should
     * dispose theirs first.
     */
    @Override
    public synchronized void close() {
        if (closed) return;
        closed = true;
        try {
            submit(() -> {
                drawable.getContext().release();
                drawable.destroy();
                return null;
            });
        } finally {
            thread.shutdown();
        }
    }
}
