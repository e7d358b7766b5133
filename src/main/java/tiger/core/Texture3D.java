package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3ES3;
import java.nio.Buffer;
import java.util.Arrays;

/**
 * A 3D texture of 8-bit, 16-bit or float texels, uploaded as stored (X fastest, slice index along r). Sizes are
 * checked against {@code GL_MAX_3D_TEXTURE_SIZE} before anything is allocated, and the unpack alignment is 1 so
 * odd widths upload correctly.
 */
public final class Texture3D extends Texture {
    private int nx, ny, nz;

    /**
     * A 3D texture; a load creates it.
     * @param name the debug name
     */
    public Texture3D(String name) {
        super(GL3ES3.GL_TEXTURE_3D, name);
    }

    /**
     * {@return the largest edge this context allows}
     * @param gl the context's GL, current on this thread
     */
    public static int maxSize(GL3ES3 gl) {
        int[] v = new int[1];
        gl.glGetIntegerv(GL3ES3.GL_MAX_3D_TEXTURE_SIZE, v, 0);
        return v[0];
    }

    /**
     * Allocates an empty texture to be filled with {@link #loadSlices}.
     * @param gl the context's GL, current on this thread
     * @param nx the size along x
     * @param ny the size along y
     * @param nz the size along z (slices)
     * @param f the format
     */
    public void loadData(GL3ES3 gl, int nx, int ny, int nz, TextureFormat f) {
        loadData(gl, nx, ny, nz, f, null);
    }

    /**
     * Allocates the texture and uploads {@code texels} (null: leave it empty).
     * @param gl the context's GL, current on this thread
     * @param nx the size along x
     * @param ny the size along y
     * @param nz the size along z (slices)
     * @param f the format
     * @param texels x fastest, then y, then z; or null
     */
    public void loadData(GL3ES3 gl, int nx, int ny, int nz, TextureFormat f, Buffer texels) {
        int max = maxSize(gl);
        if (nx <= 0 || ny <= 0 || nz <= 0) {
            throw new IllegalArgumentException(
                    "3D texture '" + name() + "' dims must be positive, got " + nx + "x" + ny + "x" + nz);
        }
        if (nx > max || ny > max || nz > max) {
            throw new IllegalArgumentException("volume " + nx + "x" + ny + "x" + nz + " is too large for this GL: "
                    + "GL_MAX_3D_TEXTURE_SIZE is " + max + " per axis");
        }
        requireSupport(gl, f);
        init(gl);
        bind(gl, 0);
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        gl.glTexImage3D(GL3ES3.GL_TEXTURE_3D, 0, f.internalFormat, nx, ny, nz, 0, f.format, f.type, texels);
        GLErrors.check(gl, "allocation of 3D texture '" + name() + "' (" + nx + "x" + ny + "x" + nz + " " + f + ")");
        this.nx = nx;
        this.ny = ny;
        this.nz = nz;
        this.format = f;
        touched();
    }

    /**
     * Uploads {@code count} consecutive slices starting at slice {@code k}, in the texture's format.
     * @param gl the context's GL, current on this thread
     * @param k the first slice
     * @param count how many slices
     * @param texels their texels, x fastest
     */
    public void loadSlices(GL3ES3 gl, int k, int count, Buffer texels) {
        requireInit();
        if (format == null) throw new IllegalStateException("3D texture '" + name() + "' has no storage yet");
        if (k < 0 || count < 0 || k + count > nz) {
            throw new IndexOutOfBoundsException("slices " + k + ".." + (k + count - 1) + " outside 0.." + (nz - 1));
        }
        bind(gl, 0);
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        gl.glTexSubImage3D(GL3ES3.GL_TEXTURE_3D, 0, 0, 0, k, nx, ny, count, format.format, format.type, texels);
        GLErrors.check(gl, "slice upload of 3D texture '" + name() + "'");
        touched();
    }

    /**
     * Uploads a box of texels, in the texture's format.
     * @param gl the context's GL, current on this thread
     * @param origin the box's first texel {@code {x, y, z}}
     * @param size the box's size {@code {sx, sy, sz}}
     * @param texels its texels, x fastest
     */
    public void loadBox(GL3ES3 gl, int[] origin, int[] size, Buffer texels) {
        requireInit();
        if (format == null) throw new IllegalStateException("3D texture '" + name() + "' has no storage yet");
        int[] n = {nx, ny, nz};
        for (int a = 0; a < 3; a++) {
            if (origin[a] < 0 || size[a] < 0 || origin[a] + size[a] > n[a]) {
                throw new IndexOutOfBoundsException("box at " + Arrays.toString(origin) + " of "
                        + Arrays.toString(size) + " outside 3D texture '" + name() + "' of "
                        + Arrays.toString(n));
            }
        }
        bind(gl, 0);
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        gl.glTexSubImage3D(
                GL3ES3.GL_TEXTURE_3D,
                0,
                origin[0],
                origin[1],
                origin[2],
                size[0],
                size[1],
                size[2],
                format.format,
                format.type,
                texels);
        GLErrors.check(gl, "box upload of 3D texture '" + name() + "'");
        touched();
    }

    /** {@return the size of the last load along x, in texels} */
    public int nx() {
        return nx;
    }

    /** {@return the size of the last load along y, in texels} */
    public int ny() {
        return ny;
    }

    /** {@return the size of the last load along z, in texels} */
    public int nz() {
        return nz;
    }

    @Override
    public long byteSize() {
        return format == null ? 0 : (long) nx * ny * nz * format.bytesPerTexel();
    }

    @Override
    public void dispose(GL3ES3 gl) {
        super.dispose(gl);
        nx = ny = nz = 0;
        format = null;
    }
}
