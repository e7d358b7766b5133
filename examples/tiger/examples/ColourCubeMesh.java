package tiger.examples;

import com.jogamp.opengl.GL3ES3;
import java.util.Map;
import tiger.core.GLResource;
import tiger.core.Geometry;
import tiger.core.ShaderProgram;
import tiger.math.Mat4;
import tiger.math.Rgb;
import tiger.math.Vec3;
import tiger.render.GeometryFrame;
import tiger.render.GeometryPainter;

/**
 * An opaque mesh for {@link tiger.render.OpaqueGeometry}: the colour-faced cube, a box of half-size {@code half}
 * centred at {@code centre} in the volume box's frame, each point coloured by its own coordinate in the cube,
 * {@code (x − centre)/(2·half) + ½} (so the corner at {@code centre − half} is black and the opposite one white).
 * GL objects are made on the first paint and freed by {@link #dispose}, on the GL thread.
 */
public final class ColourCubeMesh implements GeometryPainter, GLResource {
    private final Vec3 centre, half;
    private ShaderProgram program;
    private Geometry box;

    /**
     * The cube at {@code centre} with half-sizes {@code half}.
     * @param centre its centre in the volume box's frame
     * @param half its half-sizes, positive
     */
    public ColourCubeMesh(Vec3 centre, Vec3 half) {
        this.centre = centre;
        this.half = half;
    }

    @Override
    public void paint(GL3ES3 gl, GeometryFrame frame) {
        if (program == null) {
            program = ShaderProgram.load(gl, "raycast/box.vert", "raycast/box.frag", Map.of());
            box = Geometry.box((float) half.x(), (float) half.y(), (float) half.z());
        }
        program.use(gl);
        float[] mvp = frame.modelViewProjection(Mat4.translation(centre)).toFloatArray();
        gl.glUniformMatrix4fv(program.location(gl, "modelViewProjection"), 1, false, mvp, 0);
        box.draw(gl);
        gl.glUseProgram(0);
    }

    /** {@return the centre in the volume box's frame} */
    public Vec3 centre() {
        return centre;
    }

    /** {@return the half-sizes} */
    public Vec3 half() {
        return half;
    }

    /**
     * {@return the colour of the cube's surface at {@code p}, its coordinate in the cube clamped to [0, 1]}
     * @param p a point on the surface, in the volume box's frame
     */
    public Rgb colourAt(Vec3 p) {
        return new Rgb(
                unit((p.x() - centre.x()) / (2 * half.x()) + 0.5),
                unit((p.y() - centre.y()) / (2 * half.y()) + 0.5),
                unit((p.z() - centre.z()) / (2 * half.z()) + 0.5));
    }

    private static double unit(double v) {
        return Math.max(0, Math.min(1, v));
    }

    @Override
    public void dispose(GL3ES3 gl) {
        if (program != null) program.dispose(gl);
        if (box != null) box.dispose(gl);
        program = null;
        box = null;
    }
}
