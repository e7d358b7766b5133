package tiger.core;

import com.jogamp.opengl.GLProfile;

/**
 * The two ways Tiger DVR gets an OpenGL context, and the GLSL header each one needs. Shaders are written once
 * in the common subset of GLSL 3.30 core and GLSL ES 3.00; {@link #glslHeader()} is prepended to every stage.
 */
public enum GLRoute {
    /** Desktop OpenGL 3.3+ core profile through GLX; needs an X display (Xvfb is fine). */
    DESKTOP_GL("#version 330 core\n"),
    /** OpenGL ES 3.0+ through EGL with no display (Mesa's surfaceless platform). */
    EGL_ES("#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler3D;\n"
            + "precision highp sampler2D;\n");

    /** JVM properties the EGL route needs, set before JOGL's classes load. */
    static final String[][] EGL_PROPERTIES = {
        {"nativewindow.ws.name", ".egl"},
        {"jogl.quirks.force", "NoSurfacelessCtx"},
        {"jogl.disable.opengldesktop", "true"},
    };

    private final String glslHeader;

    GLRoute(String glslHeader) {
        this.glslHeader = glslHeader;
    }

    /** {@return the {@code #version} line and precision statements for this route} */
    public String glslHeader() {
        return glslHeader;
    }

    /** The JOGL profile this route asks for. */
    GLProfile profile() {
        return this == DESKTOP_GL ? GLProfile.get(GLProfile.GL3) : GLProfile.get(GLProfile.GLES3);
    }

    /**
     * The route for this process: the EGL route when there is no X display, desktop GL otherwise. On the EGL route
     * the JVM properties are set here if the launcher did not, which works as long as no JOGL class has loaded yet;
     * the environment variable {@code EGL_PLATFORM=surfaceless} cannot be set from Java, so its absence is an error.
     * @return the route
     */
    public static GLRoute detect() {
        String display = System.getenv("DISPLAY");
        if (display != null && !display.isEmpty()) return DESKTOP_GL;
        if (!"surfaceless".equals(System.getenv("EGL_PLATFORM"))) {
            throw new IllegalStateException("no X display and EGL_PLATFORM is not 'surfaceless': run through ./tiger, "
                    + "or set EGL_PLATFORM=surfaceless (or start under xvfb-run -a for desktop GL)");
        }
        for (String[] p : EGL_PROPERTIES) {
            if (System.getProperty(p[0]) == null) System.setProperty(p[0], p[1]);
        }
        return EGL_ES;
    }
}
