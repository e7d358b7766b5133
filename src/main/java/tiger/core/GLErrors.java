package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GLException;

/** Turns {@code glGetError} into an exception that says where it happened. */
public final class GLErrors {
    private GLErrors() {}

    /**
     * Throws if GL has recorded an error, naming {@code where}; drains every queued error.
     * @param gl the context's GL
     * @param where what was being done, for the message
     */
    public static void check(GL gl, String where) {
        int error = gl.glGetError();
        if (error == GL.GL_NO_ERROR) return;
        StringBuilder codes = new StringBuilder(name(error));
        for (int e = gl.glGetError(), n = 0; e != GL.GL_NO_ERROR && n < 16; e = gl.glGetError(), n++) {
            codes.append(", ").append(name(e));
        }
        throw new GLException("GL error in " + where + ": " + codes);
    }

    private static String name(int error) {
        switch (error) {
            case GL.GL_INVALID_ENUM:
                return "GL_INVALID_ENUM";
            case GL.GL_INVALID_VALUE:
                return "GL_INVALID_VALUE";
            case GL.GL_INVALID_OPERATION:
                return "GL_INVALID_OPERATION";
            case GL.GL_OUT_OF_MEMORY:
                return "GL_OUT_OF_MEMORY";
            case GL.GL_INVALID_FRAMEBUFFER_OPERATION:
                return "GL_INVALID_FRAMEBUFFER_OPERATION";
            default:
                return "0x" + Integer.toHexString(error);
        }
    }
}
