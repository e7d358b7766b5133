package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3ES3;
import java.util.concurrent.atomic.AtomicLong;

/**
 * A GL texture object of one target. {@link #init} creates it with linear filtering and clamp-to-edge wrapping
 * (docs/rendering.md section 1); subclasses load texels. Every load takes a new {@link #revision()}, which is how an
 * {@link Effect} knows that a pass reading this texture must run again.
 */
public abstract class Texture implements GLResource {
    /** Revisions are drawn from one counter, so no two loads of any textures ever share one. */
    private static final AtomicLong REVISIONS = new AtomicLong();

    private final int target;
    private final String name;
    private int id;
    private long revision;
    /** The texel format of the last load, null before the first; set by subclasses. */
    protected TextureFormat format;

    /**
     * A texture of GL target {@code target}; {@link #init} creates it.
     * @param target the GL target, e.g. {@code GL_TEXTURE_2D}
     * @param name the debug name
     */
    protected Texture(int target, String name) {
        this.target = target;
        this.name = name;
    }

    /**
     * Creates the texture object; a second call is a no-op.
     * @param gl the context's GL, current on this thread
     */
    public void init(GL3ES3 gl) {
        if (id != 0) return;
        int[] ids = new int[1];
        gl.glGenTextures(1, ids, 0);
        id = ids[0];
        GLObjectCounter.of(gl).created(GLObjectCounter.Kind.TEXTURE);
        gl.glBindTexture(target, id);
        gl.glTexParameteri(target, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR);
        gl.glTexParameteri(target, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR);
        gl.glTexParameteri(target, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(target, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
        if (target == GL3ES3.GL_TEXTURE_3D) {
            gl.glTexParameteri(target, GL3ES3.GL_TEXTURE_WRAP_R, GL.GL_CLAMP_TO_EDGE);
        }
    }

    /**
     * Binds this texture to texture unit {@code unit}.
     * @param gl the context's GL, current on this thread
     * @param unit the texture unit, from 0
     */
    public void bind(GL3ES3 gl, int unit) {
        requireInit();
        gl.glActiveTexture(GL.GL_TEXTURE0 + unit);
        gl.glBindTexture(target, id);
    }

    /**
     * Nearest filtering instead of linear, for lookups that must not interpolate (e.g. occupancy grids).
     * @param gl the context's GL, current on this thread
     */
    public void setNearestFilter(GL3ES3 gl) {
        requireInit();
        gl.glBindTexture(target, id);
        gl.glTexParameteri(target, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST);
        gl.glTexParameteri(target, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST);
    }

    /** {@return the GL texture name, 0 before init or after dispose} */
    public int id() {
        return id;
    }

    /** {@return the GL target} */
    public int target() {
        return target;
    }

    /** {@return the debug name} */
    public String name() {
        return name;
    }

    /** {@return the texel format of the last load, or null before the first} */
    public TextureFormat format() {
        return format;
    }

    /**
     * {@return the stamp of the last load or draw; a new one, never used before, whenever the texels may have changed}
     */
    public long revision() {
        return revision;
    }

    /**
     * Bytes of texture memory this texture holds.
     * @return the bytes
     */
    public abstract long byteSize();

    /** Takes a new revision: subclasses call it whenever the texels may have changed. */
    protected void touched() {
        revision = REVISIONS.incrementAndGet();
    }

    /**
     * Checks that the texture exists.
     * @throws IllegalStateException before init or after dispose
     */
    protected void requireInit() {
        if (id == 0) throw new IllegalStateException("texture '" + name + "' is not initialized or was disposed");
    }

    /**
     * Checks that the context can sample {@code f} with linear filtering.
     * @param gl the context's GL, current on this thread
     * @param f the format
     */
    protected static void requireSupport(GL3ES3 gl, TextureFormat f) {
        String ext = f.requiredExtension();
        if (gl.isGLES() && ext != null && !gl.isExtensionAvailable(ext)) {
            throw new UnsupportedOperationException(
                    "texture format " + f + " needs " + ext + ", which this GLES context lacks");
        }
    }

    @Override
    public void dispose(GL3ES3 gl) {
        if (id == 0) return;
        gl.glDeleteTextures(1, new int[] {id}, 0);
        GLObjectCounter.of(gl).deleted(GLObjectCounter.Kind.TEXTURE);
        id = 0;
    }
}
