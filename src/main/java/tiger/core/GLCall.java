package tiger.core;

import com.jogamp.opengl.GL3ES3;

/** Work to run on a GL thread with its context current. */
@FunctionalInterface
public interface GLCall<T> {
    T call(GL3ES3 gl) throws Exception;
}
