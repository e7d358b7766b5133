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
import tiger.volume.ValueRange;

/**
 * The thesis's Texture3DExample as an Effect: one pass that draws a slice of a {@link VolumeTexture}, as stored,
 * into a float target of the slice's size (see {@code shaders/slice/slice.frag} for the pixel layout). The
 * target is float so the normalized value survives to the readback unrounded.
 */
public final class SliceEffect implements GLResource {
    private final VolumeTexture volume;
    private final Geometry triangle = Geometry.fullScreenTriangle();
    private final Framebuffer target = new Framebuffer("slice", false, TextureFormat.RGBA32F);
    private final Effect effect = new Effect();
    private ShaderProgram program;
    private Pass pass;

    /**
     * Draws slices of {@code volume}, which must already be uploaded; call on the GL thread.
     * @param gl the context's GL, current on this thread
     * @param volume the uploaded volume
     */
    public SliceEffect(GL3ES3 gl, VolumeTexture volume) {
        this.volume = volume;
        program = ShaderProgram.load(gl, "common/fullscreen.vert", "slice/slice.frag", Map.of());
        pass = new Pass("slice", program, triangle, target).input("volume", volume.texture());
        effect.add(pass);
        setRange(ValueRange.of(volume.volume()));
        setSlice(gl, SliceAxis.Z, (volume.volume().nz() - 1) / 2.0); // the middle slice, 0 of a single one
    }

    /**
     * Sets the value range mapped to black..white.
     * @param range the normalization range
     */
    public void setRange(ValueRange range) {
        pass.uniforms().setFloat("valueMapping", volume.valueMapping(range));
    }

    /**
     * Chooses the slice: {@code position} in voxel-index units along {@code axis} (an integer shows a voxel slice
     * exactly; between two, the slices are interpolated). Resizes the target to the slice's size.
     * @param gl the context's GL, current on this thread
     * @param axis the axis the slice is taken across
     * @param position the voxel index along {@code axis}
     */
    public void setSlice(GL3ES3 gl, SliceAxis axis, double position) {
        int n = axis == SliceAxis.X
                ? volume.volume().nx()
                : axis == SliceAxis.Y ? volume.volume().ny() : volume.volume().nz();
        if (!(position >= 0 && position <= n - 1)) {
            throw new IllegalArgumentException("slice " + position + " outside 0.." + (n - 1) + " along " + axis);
        }
        int w = axis == SliceAxis.X ? volume.volume().ny() : volume.volume().nx();
        int h = axis == SliceAxis.Z ? volume.volume().ny() : volume.volume().nz();
        target.resize(gl, w, h);
        pass.uniforms().setInt("axis", axis.ordinal()).setFloat("slice", (float) ((position + 0.5) / n));
    }

    /**
     * Renders if something changed.
     * @param gl the context's GL, current on this thread
     * @return which passes ran
     */
    public Effect.FrameReport render(GL3ES3 gl) {
        return effect.render(gl);
    }

    /**
     * {@return the last slice as normalized values, row 0 at the top}
     * @param gl the context's GL, current on this thread
     */
    public float[] values(GL3ES3 gl) {
        float[] rgba = target.readFloats(gl, 0);
        float[] v = new float[rgba.length / 4];
        for (int i = 0; i < v.length; i++) v[i] = rgba[4 * i];
        return v;
    }

    /**
     * {@return the last slice as the contract's 8-bit grey: {@code round(255·v)}}
     * @param gl the context's GL, current on this thread
     */
    public BufferedImage image(GL3ES3 gl) {
        float[] v = values(gl);
        BufferedImage img = new BufferedImage(target.width(), target.height(), BufferedImage.TYPE_BYTE_GRAY);
        byte[] px = ((java.awt.image.DataBufferByte) img.getRaster().getDataBuffer()).getData();
        for (int i = 0; i < v.length; i++) px[i] = (byte) Math.round(255 * v[i]);
        return img;
    }

    /** {@return the framebuffer holding the last slice, for display} */
    public Framebuffer target() {
        return target;
    }

    @Override
    public void dispose(GL3ES3 gl) {
        target.dispose(gl);
        triangle.dispose(gl);
        if (program != null) program.dispose(gl);
    }
}
