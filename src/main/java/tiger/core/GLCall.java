package tiger.core;

import com.jogamp.opengl.GL3ES3;

/** Work to run on a GL thread with its context current. */
@FunctionalInterface
public interface GLCall<T> {
    /**
     * Does the work.
     * @param gl the context's GL, current on this thread
     * @return the result
     * @throws Exception whatever the work throws; {@link OffscreenContext#call} passes it on
     */
    T call(GL3ES3 gl) throws Exception;
}
