package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GLContext;
import java.util.EnumMap;
import java.util.Map;

/**
 * Counts the live GL objects the toolkit created in one context, by kind, so that tests can prove a renderer
 * frees everything it made. The counter travels with the context (attached to it), so nothing is global.
 */
public final class GLObjectCounter {
    /** The kinds of GL object the toolkit creates. */
    public enum Kind {
        /** A texture object. */
        TEXTURE,
        /** A framebuffer object. */
        FRAMEBUFFER,
        /** A linked program. */
        PROGRAM,
        /** A shader object, alive only while its program is built. */
        SHADER,
        /** A vertex or index buffer. */
        BUFFER,
        /** A vertex array object. */
        VERTEX_ARRAY
    }

    private static final String KEY = GLObjectCounter.class.getName();
    private final Map<Kind, Integer> live = new EnumMap<>(Kind.class);

    private GLObjectCounter() {}

    /**
     * The counter of the context that {@code gl} belongs to.
     * @param gl any GL of the context
     * @return its counter, made on first use
     */
    public static synchronized GLObjectCounter of(GL gl) {
        GLContext context = gl.getContext();
        GLObjectCounter c = (GLObjectCounter) context.getAttachedObject(KEY);
        if (c == null) {
            c = new GLObjectCounter();
            context.attachObject(KEY, c);
        }
        return c;
    }

    synchronized void created(Kind kind) {
        live.merge(kind, 1, Integer::sum);
    }

    synchronized void deleted(Kind kind) {
        live.merge(kind, -1, Integer::sum);
    }

    /**
     * {@return how many objects of {@code kind} are alive}
     * @param kind the kind of GL object
     */
    public synchronized int live(Kind kind) {
        return live.getOrDefault(kind, 0);
    }

    /** {@return how many objects of all kinds are alive} */
    public synchronized int total() {
        return live.values().stream().mapToInt(Integer::intValue).sum();
    }

    @Override
    public synchronized String toString() {
        return "live GL objects " + live;
    }
}
