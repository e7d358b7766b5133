package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.nio.FloatBuffer;
import java.util.ArrayList;
import java.util.List;

/**
 * A render target: colour attachments that are {@link Texture2D}s (so later passes can read them) in 8-bit,
 * half-float or float formats, and an optional float depth attachment, a texture too ({@link #depth()}). Construction
 * checks completeness and frees whatever it half built when it fails. Readbacks return rows top first, as images are
 * stored.
 */
public final class Framebuffer implements GLResource {
    private final String name;
    private final List<TextureFormat> formats;
    private final boolean depth;
    private final List<Texture2D> colours = new ArrayList<>();
    private Texture2D depthTexture;
    private int id, width, height;
    private int drawBuffers; // how many colour attachments draws write, from the first
    // a frame's float readback is megabytes: a fresh direct buffer per frame is fresh memory to fault in, and garbage
    private FloatBuffer floatReadback;

    /**
     * Describes a target; GL storage is made by {@link #resize}.
     * @param name the debug name
     * @param depth whether to attach a depth buffer
     * @param formats one colour attachment per format
     */
    public Framebuffer(String name, boolean depth, TextureFormat... formats) {
        if (formats.length == 0)
            throw new IllegalArgumentException("framebuffer '" + name + "' needs a colour attachment");
        this.name = name;
        this.depth = depth;
        this.formats = List.of(formats);
    }

    /**
     * Makes (or remakes) the storage at {@code w×h}; a call with the current size does nothing.
     * @param gl the context's GL, current on this thread
     * @param w the width in pixels
     * @param h the height in pixels
     */
    public void resize(GL3ES3 gl, int w, int h) {
        if (w <= 0 || h <= 0)
            throw new IllegalArgumentException("framebuffer '" + name + "' size must be positive, got " + w + "x" + h);
        if (id != 0 && w == width && h == height) return;
        dispose(gl);
        try {
            build(gl, w, h);
        } catch (RuntimeException e) {
            dispose(gl);
            throw e;
        }
    }

    private void build(GL3ES3 gl, int w, int h) {
        for (TextureFormat f : formats) {
            String ext = f.renderExtension();
            if (gl.isGLES() && ext != null && !gl.isExtensionAvailable(ext)) {
                throw new UnsupportedOperationException(
                        "framebuffer '" + name + "': rendering to " + f + " needs " + ext);
            }
        }
        int[] ids = new int[1];
        gl.glGenFramebuffers(1, ids, 0);
        id = ids[0];
        GLObjectCounter.of(gl).created(GLObjectCounter.Kind.FRAMEBUFFER);
        width = w;
        height = h;
        for (int i = 0; i < formats.size(); i++) {
            Texture2D t = new Texture2D(name + ".colour" + i);
            colours.add(t);
            t.load(gl, w, h, formats.get(i), null);
            t.setNearestFilter(gl);
        }
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, id);
        int[] drawBuffers = new int[colours.size()];
        for (int i = 0; i < colours.size(); i++) {
            gl.glFramebufferTexture2D(
                    GL.GL_FRAMEBUFFER,
                    GL.GL_COLOR_ATTACHMENT0 + i,
                    GL.GL_TEXTURE_2D,
                    colours.get(i).id(),
                    0);
            drawBuffers[i] = GL.GL_COLOR_ATTACHMENT0 + i;
        }
        gl.glDrawBuffers(drawBuffers.length, drawBuffers, 0);
        this.drawBuffers = drawBuffers.length;
        if (depth) {
            depthTexture = new Texture2D(name + ".depth");
            depthTexture.load(gl, w, h, TextureFormat.DEPTH32F, null);
            depthTexture.setNearestFilter(gl);
            gl.glFramebufferTexture2D(
                    GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_TEXTURE_2D, depthTexture.id(), 0);
        }
        int status = gl.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER);
        bindDefault(gl);
        if (status != GL.GL_FRAMEBUFFER_COMPLETE) {
            throw new IllegalStateException("framebuffer '" + name + "' " + formats + " " + w + "x" + h
                    + " is incomplete: " + statusName(status));
        }
        GLErrors.check(gl, "creation of framebuffer '" + name + "'");
    }

    private static String statusName(int status) {
        switch (status) {
            case GL.GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
                return "incomplete attachment";
            case GL.GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
                return "missing attachment";
            case GL.GL_FRAMEBUFFER_UNSUPPORTED:
                return "format combination unsupported";
            case GL3ES3.GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
                return "incomplete multisample";
            default:
                return "status 0x" + Integer.toHexString(status);
        }
    }

    /**
     * Binds for drawing and sets the viewport to the whole target.
     * @param gl the context's GL, current on this thread
     */
    public void bind(GL3ES3 gl) {
        bind(gl, formats.size());
    }

    /**
     * Binds for drawing into the first {@code attachments} colour attachments only (the others keep what they hold:
     * a draw writes no output it does not need) and sets the viewport to the whole target.
     * @param gl the context's GL, current on this thread
     * @param attachments how many colour attachments to draw into, from the first
     */
    public void bind(GL3ES3 gl, int attachments) {
        requireBuilt();
        if (attachments < 1 || attachments > formats.size()) {
            throw new IllegalArgumentException("framebuffer '" + name + "' has " + formats.size()
                    + " colour attachments, cannot draw into " + attachments);
        }
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, id);
        if (attachments != drawBuffers) {
            int[] buffers = new int[attachments];
            for (int i = 0; i < attachments; i++) buffers[i] = GL.GL_COLOR_ATTACHMENT0 + i;
            gl.glDrawBuffers(attachments, buffers, 0);
            drawBuffers = attachments;
        }
        gl.glViewport(0, 0, width, height);
    }

    /**
     * Binds the context's own framebuffer again. That is not always 0: JOGL's offscreen drawables and GLJPanel draw
     * into a framebuffer object of their own, and binding 0 there leaves no valid target.
     * @param gl the context's GL, current on this thread
     */
    public static void bindDefault(GL3ES3 gl) {
        gl.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, gl.getDefaultDrawFramebuffer());
        gl.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, gl.getDefaultReadFramebuffer());
    }

    /**
     * Marks the attachments as rewritten, so that passes reading them run again: a {@link Pass} calls it after its
     * draw, and so must code that draws into the target itself.
     */
    public void rendered() {
        for (Texture2D t : colours) t.touched();
        if (depthTexture != null) depthTexture.touched();
    }

    /**
     * A stamp of what the target holds: it changes with every draw into it and with new storage, and no two
     * contents of any target share one, so a pass that remembers the stamp its own draw left can tell whether
     * anything else drew here since.
     */
    long contents() {
        return colours.isEmpty() ? 0 : colours.get(0).revision();
    }

    /**
     * Colour attachment {@code i}, readable by later passes.
     * @param i the attachment, from 0
     * @return its texture
     */
    public Texture2D colour(int i) {
        requireBuilt();
        return colours.get(i);
    }

    /**
     * {@return the depth attachment, window depth in [0, 1], readable by later passes}
     * @throws IllegalStateException when the target has none, or no storage yet
     */
    public Texture2D depth() {
        requireBuilt();
        if (depthTexture == null) throw new IllegalStateException("framebuffer '" + name + "' has no depth attachment");
        return depthTexture;
    }

    /** {@return the width of the attachments in pixels (0 before the first resize)} */
    public int width() {
        return width;
    }

    /** {@return how many colour attachments the target has} */
    public int colourCount() {
        return formats.size();
    }

    /** {@return the height of the attachments in pixels (0 before the first resize)} */
    public int height() {
        return height;
    }

    /** {@return the debug name} */
    public String name() {
        return name;
    }

    /** {@return the GL framebuffer name, 0 before the first resize or after dispose} */
    public int id() {
        return id;
    }

    /**
     * Reads attachment {@code i} as 8-bit RGB(A), rows top first.
     * @param gl the context's GL, current on this thread
     * @param i the attachment
     * @param alpha whether to keep the alpha channel
     * @return the image
     */
    public BufferedImage readImage(GL3ES3 gl, int i, boolean alpha) {
        requireBuilt();
        ByteBuffer px = ByteBuffer.allocateDirect(width * height * 4);
        readInto(gl, i, GL.GL_UNSIGNED_BYTE, px);
        BufferedImage img =
                new BufferedImage(width, height, alpha ? BufferedImage.TYPE_INT_ARGB : BufferedImage.TYPE_INT_RGB);
        // straight into the image's pixels: setRGB converts each one through the colour model, which costs a
        // progressive view's frame more than its reduced ray pass
        int[] pixels = ((java.awt.image.DataBufferInt) img.getRaster().getDataBuffer()).getData();
        byte[] rgba = new byte[width * 4];
        for (int y = 0; y < height; y++) {
            px.get((height - 1 - y) * width * 4, rgba);
            for (int x = 0, o = 0; x < width; x++, o += 4) {
                int a = alpha ? (rgba[o + 3] & 0xFF) : 0xFF;
                pixels[y * width + x] =
                        a << 24 | (rgba[o] & 0xFF) << 16 | (rgba[o + 1] & 0xFF) << 8 | (rgba[o + 2] & 0xFF);
            }
        }
        return img;
    }

    /**
     * Reads attachment {@code i} as float RGBA, {@code 4·w·h} values, rows top first. An 8-bit attachment is read
     * as bytes and divided by 255 (GLES reads normalized targets only as bytes).
     * @param gl the context's GL, current on this thread
     * @param i the attachment
     * @return the values
     */
    public float[] readFloats(GL3ES3 gl, int i) {
        return readFloats(gl, i, null);
    }

    /**
     * Reads attachment {@code i} as {@link #readFloats(GL3ES3, int)} does, into {@code reuse} when it holds
     * {@code 4·w·h} values, so that a caller reading every frame allocates nothing.
     * @param gl the context's GL, current on this thread
     * @param i the attachment
     * @param reuse an array from an earlier call, or null
     * @return the values: {@code reuse}, or a new array when it was null or of another size
     */
    public float[] readFloats(GL3ES3 gl, int i, float[] reuse) {
        requireBuilt();
        int n = width * height * 4;
        float[] out = reuse != null && reuse.length == n ? reuse : new float[n];
        if (!formats.get(i).isFloat()) {
            ByteBuffer px = ByteBuffer.allocateDirect(n);
            readInto(gl, i, GL.GL_UNSIGNED_BYTE, px);
            for (int y = 0; y < height; y++) {
                int from = (height - 1 - y) * width * 4;
                for (int x = 0; x < width * 4; x++) out[y * width * 4 + x] = (px.get(from + x) & 0xFF) / 255f;
            }
            return out;
        }
        if (floatReadback == null || floatReadback.capacity() != n) {
            floatReadback = ByteBuffer.allocateDirect(n * 4)
                    .order(java.nio.ByteOrder.nativeOrder())
                    .asFloatBuffer();
        }
        FloatBuffer px = floatReadback;
        px.clear();
        readInto(gl, i, GL.GL_FLOAT, px);
        for (int y = 0; y < height; y++) {
            px.position((height - 1 - y) * width * 4);
            px.get(out, y * width * 4, width * 4);
        }
        return out;
    }

    private void readInto(GL3ES3 gl, int i, int type, java.nio.Buffer into) {
        // GLJPanel reads its own frames through a pixel-pack buffer; ours go to client memory
        int[] packBuffer = new int[1];
        gl.glGetIntegerv(GL3ES3.GL_PIXEL_PACK_BUFFER_BINDING, packBuffer, 0);
        gl.glBindBuffer(GL3ES3.GL_PIXEL_PACK_BUFFER, 0);
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, id);
        gl.glReadBuffer(GL.GL_COLOR_ATTACHMENT0 + i);
        gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1);
        gl.glReadPixels(0, 0, width, height, GL.GL_RGBA, type, into);
        bindDefault(gl);
        gl.glBindBuffer(GL3ES3.GL_PIXEL_PACK_BUFFER, packBuffer[0]);
        GLErrors.check(gl, "readback of framebuffer '" + name + "' attachment " + i);
    }

    private void requireBuilt() {
        if (id == 0) throw new IllegalStateException("framebuffer '" + name + "' has no storage: call resize first");
    }

    @Override
    public void dispose(GL3ES3 gl) {
        for (Texture2D t : colours) t.dispose(gl);
        colours.clear();
        if (depthTexture != null) depthTexture.dispose(gl);
        depthTexture = null;
        if (id != 0) {
            gl.glDeleteFramebuffers(1, new int[] {id}, 0);
            GLObjectCounter.of(gl).deleted(GLObjectCounter.Kind.FRAMEBUFFER);
            id = 0;
        }
        width = height = 0;
    }
}
