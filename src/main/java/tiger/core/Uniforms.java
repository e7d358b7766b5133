package tiger.core;

import com.jogamp.opengl.GL3ES3;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * A pass's uniform values by name. A setter that changes a value bumps {@link #revision()}; setting the same
 * value again does not, which is what lets an {@link Effect} skip a pass whose uniforms are unchanged.
 */
public final class Uniforms {
    private enum Kind {
        FLOAT,
        INT,
        UINT,
        MAT4
    }

    private record Value(Kind kind, float[] floats, int[] ints) {
        boolean same(Value o) {
            return o != null && kind == o.kind && Arrays.equals(floats, o.floats) && Arrays.equals(ints, o.ints);
        }
    }

    private final Map<String, Value> values = new LinkedHashMap<>();
    private long revision;

    /**
     * Sets a float, vec2, vec3 or vec4 uniform (1 to 4 values).
     * @param name the uniform
     * @param v 1 to 4 values
     * @return these uniforms
     */
    public Uniforms setFloat(String name, float... v) {
        checkSize(name, v.length);
        return put(name, new Value(Kind.FLOAT, v.clone(), null));
    }

    /**
     * Sets an int (or sampler), ivec2, ivec3 or ivec4 uniform.
     * @param name the uniform
     * @param v 1 to 4 values
     * @return these uniforms
     */
    public Uniforms setInt(String name, int... v) {
        checkSize(name, v.length);
        return put(name, new Value(Kind.INT, null, v.clone()));
    }

    /**
     * Sets a uint or uvecN uniform; values are read as unsigned 32-bit.
     * @param name the uniform
     * @param v 1 to 4 values
     * @return these uniforms
     */
    public Uniforms setUint(String name, int... v) {
        checkSize(name, v.length);
        return put(name, new Value(Kind.UINT, null, v.clone()));
    }

    /**
     * Sets a mat4 uniform from 16 column-major values.
     * @param name the uniform
     * @param columnMajor 16 values
     * @return these uniforms
     */
    public Uniforms setMatrix(String name, float[] columnMajor) {
        if (columnMajor.length != 16)
            throw new IllegalArgumentException(name + ": a mat4 takes 16 values, got " + columnMajor.length);
        return put(name, new Value(Kind.MAT4, columnMajor.clone(), null));
    }

    private static void checkSize(String name, int n) {
        if (n < 1 || n > 4) throw new IllegalArgumentException(name + ": a uniform takes 1 to 4 values, got " + n);
    }

    private Uniforms put(String name, Value v) {
        if (!v.same(values.get(name))) {
            values.put(name, v);
            revision++;
        }
        return this;
    }

    /** {@return a stamp that changes whenever any value changes} */
    public long revision() {
        return revision;
    }

    /** Uploads every value to {@code program}, which must be in use. */
    void apply(GL3ES3 gl, ShaderProgram program) {
        for (Map.Entry<String, Value> e : values.entrySet()) {
            int loc = program.location(gl, e.getKey());
            if (loc < 0) continue;
            Value v = e.getValue();
            switch (v.kind) {
                case MAT4:
                    gl.glUniformMatrix4fv(loc, 1, false, v.floats, 0);
                    break;
                case FLOAT:
                    switch (v.floats.length) {
                        case 1:
                            gl.glUniform1fv(loc, 1, v.floats, 0);
                            break;
                        case 2:
                            gl.glUniform2fv(loc, 1, v.floats, 0);
                            break;
                        case 3:
                            gl.glUniform3fv(loc, 1, v.floats, 0);
                            break;
                        default:
                            gl.glUniform4fv(loc, 1, v.floats, 0);
                    }
                    break;
                case INT:
                    switch (v.ints.length) {
                        case 1:
                            gl.glUniform1iv(loc, 1, v.ints, 0);
                            break;
                        case 2:
                            gl.glUniform2iv(loc, 1, v.ints, 0);
                            break;
                        case 3:
                            gl.glUniform3iv(loc, 1, v.ints, 0);
                            break;
                        default:
                            gl.glUniform4iv(loc, 1, v.ints, 0);
                    }
                    break;
                default:
                    switch (v.ints.length) {
                        case 1:
                            gl.glUniform1uiv(loc, 1, v.ints, 0);
                            break;
                        case 2:
                            gl.glUniform2uiv(loc, 1, v.ints, 0);
                            break;
                        case 3:
                            gl.glUniform3uiv(loc, 1, v.ints, 0);
                            break;
                        default:
                            gl.glUniform4uiv(loc, 1, v.ints, 0);
                    }
            }
        }
    }
}
