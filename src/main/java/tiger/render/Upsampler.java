package tiger.render;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.util.Map;
import tiger.core.Effect;
import tiger.core.Framebuffer;
import tiger.core.GLResource;
import tiger.core.Geometry;
import tiger.core.Pass;
import tiger.core.ShaderProgram;
import tiger.core.TextureFormat;

/**
 * The upsampling pass of a progressive view: a reduced-resolution composite (colour attachment 0 of a
 * {@link VolumeRenderer#target()}) enlarged bilinearly into an 8-bit target of the display's size and read back as
 * an image. A preview only: the exact image of a frame is {@link VolumeRenderer#image}. GL thread only.
 */
public final class Upsampler implements GLResource {
    private final ShaderProgram program;
    private final Geometry triangle = Geometry.fullScreenTriangle();
    private final Framebuffer display = new Framebuffer("display", false, TextureFormat.RGBA8);
    private final Pass pass;
    private final Effect effect;
    private final Framebuffer source;

    /**
     * An upsampler of {@code source}'s attachment 0 (resolved at each frame, so the source may be resized); call on
     * the GL thread.
     * @param gl the context's GL, current on this thread
     * @param source the framebuffer to enlarge
     */
    public Upsampler(GL3ES3 gl, Framebuffer source) {
        program = ShaderProgram.load(gl, "common/fullscreen.vert", "common/upsample.frag", Map.of());
        pass = new Pass("upsample", program, triangle, display).input("image", source, 0);
        effect = new Effect().add(pass);
        this.source = source;
    }

    /**
     * {@return the source enlarged to {@code width×height}, rows top first}
     * @param gl the context's GL, current on this thread
     * @param width the width in pixels
     * @param height the height in pixels
     */
    public BufferedImage image(GL3ES3 gl, int width, int height) {
        display.resize(gl, width, height);
        pass.uniforms().setFloat("sourceSize", source.width(), source.height()).setFloat("targetSize", width, height);
        effect.render(gl);
        return display.readImage(gl, 0, false);
    }

    @Override
    public void dispose(GL3ES3 gl) {
        display.dispose(gl);
        triangle.dispose(gl);
        program.dispose(gl);
    }
}
