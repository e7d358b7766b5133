package tiger.bench;

import com.jogamp.common.util.VersionNumber;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL3ES3;
import tiger.core.GLResource;

/**
 * Times frames on the GL thread. Where the context counts time (GL 3.3 or {@code GL_ARB_timer_query} on desktop,
 * {@code GL_EXT_disjoint_timer_query} on GLES) a {@code GL_TIME_ELAPSED} query brackets the frame's commands, so
 * that the time is the driver's and not the JVM's; the wall time from submission to {@code glFinish} is taken in
 * any case, and is the frame time where there is no timer. On GLES a frame whose query reports
 * {@code GL_GPU_DISJOINT} (the counter was disturbed, e.g. by a clock change) keeps only its wall time.
 * <p>
 * The begin of the query is flushed on its own: llvmpipe bins it with the commands that follow, and when a frame
 * is a single pass into a framebuffer it already drew into, the query then counts a few milliseconds of a frame
 * that takes hundreds. Flushed first, it counts the whole frame (as {@link #describe} reports, against the wall).
 */
public final class FrameClock implements GLResource {
    private static final VersionNumber TIMER_QUERY_CORE = new VersionNumber(3, 3, 0);

    private final String timerExtension;
    private final int[] query = new int[1];
    private int disjointFrames, timedFrames;
    private double gpuTotalMs, wallTotalMs;

    private FrameClock(String timerExtension) {
        this.timerExtension = timerExtension;
    }

    /** A clock for the current context, with a timer query if it has one. */
    public static FrameClock detect(GL3ES3 gl) {
        String extension = timerExtension(gl);
        FrameClock clock = new FrameClock(extension);
        if (extension != null) gl.glGenQueries(1, clock.query, 0);
        return clock;
    }

    private static String timerExtension(GL3ES3 gl) {
        String name;
        if (gl.isGLES()) {
            name = "GL_EXT_disjoint_timer_query";
            if (!gl.isExtensionAvailable(name)) return null;
        } else {
            name = "GL_ARB_timer_query";
            if (gl.getContext().getGLVersionNumber().compareTo(TIMER_QUERY_CORE) < 0
                    && !gl.isExtensionAvailable(name)) {
                return null;
            }
        }
        int[] bits = new int[1];
        gl.glGetQueryiv(GL2ES2.GL_TIME_ELAPSED, GL2ES2.GL_QUERY_COUNTER_BITS, bits, 0);
        return bits[0] > 0 ? name : null;
    }

    /** Whether frames carry a timer query's time. */
    public boolean hasTimerQuery() {
        return timerExtension != null;
    }

    /** One line for the report: which clock gives the frame times, and how the two clocks compared so far. */
    public String describe() {
        if (!hasTimerQuery()) return "no timer query in this context: glFinish and System.nanoTime (wall time)";
        return "GL timer query (GL_TIME_ELAPSED, " + timerExtension + "); wall time to glFinish recorded beside it"
                + (timedFrames > 0
                        ? "; over " + timedFrames + " frames the timer query counted "
                                + Formats.fixed(100 * gpuTotalMs / wallTotalMs, 0) + "% of the wall time"
                        : "")
                + (disjointFrames > 0 ? "; " + disjointFrames + " disjoint frame(s) timed by the wall clock" : "");
    }

    /** Runs {@code frame} (GL commands of one frame) after draining earlier work, and times it. */
    public FrameTime time(GL3ES3 gl, Runnable frame) {
        gl.glFinish();
        if (gl.isGLES() && hasTimerQuery()) disjoint(gl); // reading the flag clears it
        long start = System.nanoTime();
        if (hasTimerQuery()) {
            gl.glBeginQuery(GL2ES2.GL_TIME_ELAPSED, query[0]);
            gl.glFlush(); // see the class comment
        }
        frame.run();
        if (hasTimerQuery()) gl.glEndQuery(GL2ES2.GL_TIME_ELAPSED);
        gl.glFinish();
        double wallMs = (System.nanoTime() - start) / 1e6;
        if (!hasTimerQuery()) return new FrameTime(Double.NaN, wallMs);
        long[] elapsed = new long[1];
        gl.glGetQueryObjectui64v(query[0], GL2ES2.GL_QUERY_RESULT, elapsed, 0);
        if (gl.isGLES() && disjoint(gl)) {
            disjointFrames++;
            return new FrameTime(Double.NaN, wallMs);
        }
        timedFrames++;
        gpuTotalMs += elapsed[0] / 1e6;
        wallTotalMs += wallMs;
        return new FrameTime(elapsed[0] / 1e6, wallMs);
    }

    private static boolean disjoint(GL3ES3 gl) {
        int[] flag = new int[1];
        gl.glGetIntegerv(GL2ES2.GL_GPU_DISJOINT, flag, 0);
        return flag[0] != GL.GL_FALSE;
    }

    @Override
    public void dispose(GL3ES3 gl) {
        if (query[0] != 0) gl.glDeleteQueries(1, query, 0);
        query[0] = 0;
    }
}
