package tiger.bench;

/**
 * How long one frame took, both ways the harness measures it.
 *
 * @param gpuMs  time elapsed between the frame's first and last GL command as a timer query counts it, in ms;
 *               NaN where the context has no timer query or the query was disjoint
 * @param wallMs wall time from submitting the frame to the return of {@code glFinish}, in ms
 */
public record FrameTime(double gpuMs, double wallMs) {
    /** The frame time reports use: the timer query's where there is one, else the wall clock's. */
    public double ms() {
        return Double.isNaN(gpuMs) ? wallMs : gpuMs;
    }
}
