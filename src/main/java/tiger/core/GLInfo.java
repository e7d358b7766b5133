package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;

/** What a context turned out to be: its route and the driver's own strings. */
public record GLInfo(GLRoute route, String version, String renderer, String glslVersion) {
    static GLInfo query(GLRoute route, GL gl) {
        return new GLInfo(
                route,
                gl.glGetString(GL.GL_VERSION),
                gl.glGetString(GL.GL_RENDERER),
                gl.glGetString(GL2ES2.GL_SHADING_LANGUAGE_VERSION));
    }

    /**
     * One line for logs and benchmark reports.
     * @return route, version, renderer and GLSL version
     */
    public String describe() {
        return route + ": " + version + " | " + renderer + " | GLSL " + glslVersion;
    }
}
