package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3ES3;
import java.nio.Buffer;
import java.nio.FloatBuffer;

/**
 * A 2D texture. Rows are uploaded bottom first, as GL counts them, so texture coordinate {@code t = 0} is the
 * bottom row of an image (docs/rendering.md section 3 reads 2D transfer functions that way).
 */
public final class Texture2D extends Texture {
    private int width, height;

    /**
     * A 2D texture; a load creates it.
     * @param name the debug name
     */
    public Texture2D(String name) {
        super(GL.GL_TEXTURE_2D, name);
    }

    /**
     * Uploads float RGBA texels, rows bottom first, {@code 4·w·h} values.
     * @param gl the context's GL, current on this thread
     * @param w the width in texels
     * @param h the height in texels
     * @param f the texture's format
     * @param rgba the values
     */
    public void loadRgba(GL3ES3 gl, int w, int h, TextureFormat f, float[] rgba) {
        if (rgba.length != 4 * w * h)
            throw new IllegalArgumentException("need " + 4 * w * h + " floats, got " + rgba.length);
        load(gl, w, h, f, FloatBuffer.wrap(rgba));
    }

    /**
     * Uploads texels in format {@code f}. A load of the same size and format replaces the texels in place
     * ({@code glTexSubImage2D}), so a transfer-function edit costs no reallocation.
     * @param gl the context's GL, current on this thread
     * @param w the width in texels
     * @param h the height in texels
     * @param f the format
     * @param texels the texels, rows bottom first
     */
    public void load(GL3ES3 gl, int w, int h, TextureFormat f, Buffer texels) {
        if (w <= 0 || h <= 0)
            throw new IllegalArgumentException("texture '" + name() + "' size must be positive, got " + w + "x" + h);
        requireSupport(gl, f);
        init(gl);
        bind(gl, 0);
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        if (w == width && h == height && f == format) {
            gl.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, w, h, f.format, f.type, texels);
        } else {
            gl.glTexImage2D(GL.GL_TEXTURE_2D, 0, f.internalFormat, w, h, 0, f.format, f.type, texels);
            width = w;
            height = h;
            format = f;
        }
        GLErrors.check(gl, "upload of texture '" + name() + "' (" + w + "x" + h + " " + f + ")");
        touched();
    }

    /** {@return the width of the last load in texels} */
    public int width() {
        return width;
    }

    /** {@return the height of the last load in texels} */
    public int height() {
        return height;
    }

    @Override
    public long byteSize() {
        return format == null ? 0 : (long) width * height * format.bytesPerTexel();
    }

    @Override
    public void dispose(GL3ES3 gl) {
        super.dispose(gl);
        width = height = 0;
        format = null;
    }
}
