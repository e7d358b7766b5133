package tiger.core;

import com.jogamp.opengl.GL3ES3;
import java.util.ArrayList;
import java.util.List;

/**
 * An ordered list of {@link Pass}es rendered in turn. A pass whose inputs did not change is skipped (see
 * {@link Pass#render}); {@link #render} reports which ran. In debug mode ({@code -Dtiger.gl.debug=true} or
 * {@link #setDebug}) GL errors are checked after each pass and reported with the pass's name.
 */
public class Effect {
    /** What one frame ran. */
    public record FrameReport(List<String> ran, List<String> skipped) {
        /** {@return how many passes drew} */
        public int passesRun() {
            return ran.size();
        }

        /** {@return how many passes were skipped because nothing they read or draw had changed} */
        public int passesSkipped() {
            return skipped.size();
        }
    }

    private final List<Pass> passes = new ArrayList<>();
    private boolean debug = Boolean.getBoolean("tiger.gl.debug");

    /**
     * Appends {@code pass}; passes run in the order they were added.
     * @param pass the pass to run after the others
     * @return this effect
     */
    public Effect add(Pass pass) {
        passes.add(pass);
        return this;
    }

    /**
     * Turns the check for GL errors after every pass on or off (default: the system property {@code tiger.gl.debug}).
     * @param on whether to check
     */
    public void setDebug(boolean on) {
        debug = on;
    }

    /** Makes every pass draw on the next frame, e.g. after the GL context was recreated. */
    public void invalidate() {
        for (Pass p : passes) p.invalidate();
    }

    /**
     * Renders the passes in order and says which ran.
     * @param gl the context's GL, current on this thread
     * @return the passes that ran and those skipped
     */
    public FrameReport render(GL3ES3 gl) {
        List<String> ran = new ArrayList<>(), skipped = new ArrayList<>();
        for (Pass p : passes) {
            if (p.render(gl)) {
                ran.add(p.name());
                if (debug) GLErrors.check(gl, "pass '" + p.name() + "'");
            } else {
                skipped.add(p.name());
            }
        }
        return new FrameReport(List.copyOf(ran), List.copyOf(skipped));
    }
}
