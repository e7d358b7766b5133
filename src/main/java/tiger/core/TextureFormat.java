package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL2ES3;

/**
 * The texel formats the toolkit uploads and renders into: internal format, client format and type, and the
 * bytes per texel. On GLES the 16-bit normalized formats need {@code GL_EXT_texture_norm16} and linear filtering
 * of 32-bit float needs {@code GL_OES_texture_float_linear}; {@link #requiredExtension} names them.
 */
public enum TextureFormat {
    /** 8-bit unsigned normalized, one channel. */
    R8(GL.GL_R8, GL2ES2.GL_RED, GL.GL_UNSIGNED_BYTE, 1),
    /** GL_R16 (0x822A, also GL_R16_EXT): 16-bit unsigned normalized, filtered in float. */
    R16(0x822A, GL2ES2.GL_RED, GL.GL_UNSIGNED_SHORT, 2),
    /** 16-bit float, one channel. */
    R16F(GL.GL_R16F, GL2ES2.GL_RED, GL.GL_HALF_FLOAT, 2),
    /** 32-bit float, one channel. */
    R32F(GL.GL_R32F, GL2ES2.GL_RED, GL.GL_FLOAT, 4),
    /** 8-bit unsigned normalized RGBA. */
    RGBA8(GL.GL_RGBA8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, 4),
    /** GL_RGBA16_SNORM (0x8F9B, also GL_RGBA16_SNORM_EXT): signed 16-bit normalized, {@code max(q/32767, −1)}, so 0 is exact. */
    RGBA16_SNORM(0x8F9B, GL.GL_RGBA, GL.GL_SHORT, 8),
    /** 16-bit float RGBA. */
    RGBA16F(GL.GL_RGBA16F, GL.GL_RGBA, GL.GL_HALF_FLOAT, 8),
    /** 32-bit float RGBA. */
    RGBA32F(GL.GL_RGBA32F, GL.GL_RGBA, GL.GL_FLOAT, 16),
    /** 32-bit signed integer, one channel: read with {@code texelFetch} from an {@code isampler}, never filtered. */
    R32I(GL2ES3.GL_R32I, GL2ES3.GL_RED_INTEGER, GL2ES2.GL_INT, 4),
    /** 32-bit float depth, a framebuffer's depth attachment; read with {@code texelFetch} (GLES filters it not). */
    DEPTH32F(GL2ES3.GL_DEPTH_COMPONENT32F, GL2ES2.GL_DEPTH_COMPONENT, GL.GL_FLOAT, 4);

    final int internalFormat;
    final int format;
    final int type;
    final int bytesPerTexel;

    TextureFormat(int internalFormat, int format, int type, int bytesPerTexel) {
        this.internalFormat = internalFormat;
        this.format = format;
        this.type = type;
        this.bytesPerTexel = bytesPerTexel;
    }

    /** {@return the bytes a texel takes in client memory} */
    public int bytesPerTexel() {
        return bytesPerTexel;
    }

    /** {@return whether reads from this format come back as floats wider than 8 bits} */
    public boolean isFloat() {
        return this == R16F || this == R32F || this == RGBA16F || this == RGBA32F;
    }

    /** {@return the GLES extension this format needs to be sampled with linear filtering, or null} */
    public String requiredExtension() {
        switch (this) {
            case R16:
            case RGBA16_SNORM:
                return "GL_EXT_texture_norm16";
            case R32F:
            case RGBA32F:
                return "GL_OES_texture_float_linear";
            default:
                return null;
        }
    }

    /** {@return the GLES extension needed to render into this format, or null} */
    public String renderExtension() {
        return isFloat() ? "GL_EXT_color_buffer_float" : requiredExtension();
    }
}
