package tiger.core;

import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL3ES3;
import java.util.HashMap;
import java.util.Map;

/**
 * A linked vertex + fragment program built from two {@link ShaderSource}s. Vertex attributes use explicit
 * locations ({@code layout(location = 0)} position, {@code 1} texture coordinates). Uniform locations are
 * looked up once and cached; a name the program does not use (optimized out) is ignored, so a pass may set
 * uniforms that only some variants read.
 */
public final class ShaderProgram implements GLResource {
    private final String name;
    private final Map<String, Integer> locations = new HashMap<>();
    private int id;

    private ShaderProgram(String name, int id) {
        this.name = name;
        this.id = id;
    }

    /**
     * Compiles and links {@code vertex} and {@code fragment} (paths under the shaders folder) with {@code defines}.
     * @param gl the context's GL, current on this thread
     * @param vertex the vertex shader's path
     * @param fragment the fragment shader's path
     * @param defines {@code #define}s, name to value
     * @return the linked program
     * @throws ShaderException with the file, line and driver log on a compile or link error
     */
    public static ShaderProgram load(GL3ES3 gl, String vertex, String fragment, Map<String, String> defines) {
        String header = (gl.isGLES() ? GLRoute.EGL_ES : GLRoute.DESKTOP_GL).glslHeader();
        ShaderSource vs = ShaderSource.load(vertex, header, defines);
        ShaderSource fs = ShaderSource.load(fragment, header, defines);
        GLObjectCounter counter = GLObjectCounter.of(gl);
        int v = compile(gl, GL2ES2.GL_VERTEX_SHADER, vs, vertex);
        int f;
        try {
            f = compile(gl, GL2ES2.GL_FRAGMENT_SHADER, fs, fragment);
        } catch (ShaderException e) {
            deleteShader(gl, v);
            throw e;
        }
        int program = gl.glCreateProgram();
        counter.created(GLObjectCounter.Kind.PROGRAM);
        gl.glAttachShader(program, v);
        gl.glAttachShader(program, f);
        gl.glLinkProgram(program);
        deleteShader(gl, v); // flagged for deletion; freed with the program
        deleteShader(gl, f);
        int[] ok = new int[1];
        gl.glGetProgramiv(program, GL2ES2.GL_LINK_STATUS, ok, 0);
        if (ok[0] == 0) {
            String log = programLog(gl, program);
            gl.glDeleteProgram(program);
            counter.deleted(GLObjectCounter.Kind.PROGRAM);
            throw new ShaderException(
                    "link of shaders/" + vertex + " + shaders/" + fragment + " failed:\n" + fs.mapLog(log));
        }
        return new ShaderProgram(vertex + "+" + fragment, program);
    }

    private static int compile(GL3ES3 gl, int stage, ShaderSource src, String path) {
        int shader = gl.glCreateShader(stage);
        GLObjectCounter.of(gl).created(GLObjectCounter.Kind.SHADER);
        gl.glShaderSource(shader, 1, new String[] {src.text()}, null, 0);
        gl.glCompileShader(shader);
        int[] ok = new int[1];
        gl.glGetShaderiv(shader, GL2ES2.GL_COMPILE_STATUS, ok, 0);
        if (ok[0] == 0) {
            int[] len = new int[1];
            gl.glGetShaderiv(shader, GL2ES2.GL_INFO_LOG_LENGTH, len, 0);
            byte[] log = new byte[Math.max(1, len[0])];
            gl.glGetShaderInfoLog(shader, log.length, null, 0, log, 0);
            deleteShader(gl, shader);
            String text =
                    src.mapLog(new String(log, 0, Math.max(0, len[0] - 1), java.nio.charset.StandardCharsets.UTF_8));
            throw new ShaderException("compile of shaders/" + path + " failed:\n" + text.strip());
        }
        return shader;
    }

    private static void deleteShader(GL3ES3 gl, int shader) {
        gl.glDeleteShader(shader);
        GLObjectCounter.of(gl).deleted(GLObjectCounter.Kind.SHADER);
    }

    private static String programLog(GL3ES3 gl, int program) {
        int[] len = new int[1];
        gl.glGetProgramiv(program, GL2ES2.GL_INFO_LOG_LENGTH, len, 0);
        byte[] log = new byte[Math.max(1, len[0])];
        gl.glGetProgramInfoLog(program, log.length, null, 0, log, 0);
        return new String(log, 0, Math.max(0, len[0] - 1), java.nio.charset.StandardCharsets.UTF_8);
    }

    /**
     * Makes this the current program.
     * @param gl the context's GL
     * @throws IllegalStateException after dispose
     */
    public void use(GL3ES3 gl) {
        if (id == 0) throw new IllegalStateException("program " + name + " was disposed");
        gl.glUseProgram(id);
    }

    /**
     * {@return the location of uniform {@code uniform}, or -1 when the program does not use it}
     * @param gl the context's GL, current on this thread
     * @param uniform the uniform's name
     */
    public int location(GL3ES3 gl, String uniform) {
        return locations.computeIfAbsent(uniform, u -> gl.glGetUniformLocation(id, u));
    }

    /** {@return the debug name: the shader files it was built from} */
    public String name() {
        return name;
    }

    @Override
    public void dispose(GL3ES3 gl) {
        if (id == 0) return;
        gl.glDeleteProgram(id);
        GLObjectCounter.of(gl).deleted(GLObjectCounter.Kind.PROGRAM);
        id = 0;
        locations.clear();
    }
}
