package tiger.examples;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.io.File;
import java.util.Map;
import javax.imageio.ImageIO;
import tiger.core.Effect;
import tiger.core.Framebuffer;
import tiger.core.Geometry;
import tiger.core.OffscreenContext;
import tiger.core.Pass;
import tiger.core.ShaderProgram;
import tiger.core.TextureFormat;
import tiger.math.Camera;

/**
 * The thesis's colour-faced cube: the front faces (entry points) and the back faces (exit points) of a volume's
 * box drawn with their 3D texture coordinates as colours, the first two passes of a ray caster. The box here is
 * 256×256×113 voxels at spacing 1:1:2 (CThead's shape), so it is taller than deep.
 * <p>
 * Run: {@code ./tiger example colour-cube [OUT.png]} (default {@code results/colour-cube.png}); the left half of the
 * picture shows the entry points, the right half the exit points.
 */
public final class ColourCubeExample {
    private ColourCubeExample() {}

    public static void main(String[] args) throws Exception {
        File out = new File(args.length > 0 ? args[0] : "results/colour-cube.png");
        int size = 384;
        BufferedImage[] faces;
        try (OffscreenContext context = OffscreenContext.create()) {
            faces = context.call(gl -> drawFaces(gl, size));
        }
        BufferedImage both = new BufferedImage(2 * size, size, BufferedImage.TYPE_INT_RGB);
        both.getGraphics().drawImage(faces[0], 0, 0, null);
        both.getGraphics().drawImage(faces[1], size, 0, null);
        File dir = out.getAbsoluteFile().getParentFile();
        if (!dir.isDirectory() && !dir.mkdirs()) throw new java.io.IOException("cannot create " + dir);
        ImageIO.write(both, "png", out);
        System.out.println("wrote " + out + ": entry points (front faces) left, exit points (back faces) right");
    }

    private static BufferedImage[] drawFaces(GL3ES3 gl, int size) {
        // half-sizes: extent 256 x 256 x 226, the largest scaled to 1
        Geometry box = Geometry.box(0.5f, 0.5f, 0.5f * 226 / 256);
        ShaderProgram program = ShaderProgram.load(gl, "raycast/box.vert", "raycast/box.frag", Map.of());
        Framebuffer front = new Framebuffer("front faces", false, TextureFormat.RGBA8);
        Framebuffer back = new Framebuffer("back faces", false, TextureFormat.RGBA8);
        try {
            front.resize(gl, size, size);
            back.resize(gl, size, size);
            Camera camera = Camera.defaults();
            float[] mvp = camera.projection(1, 0.1, 10).times(camera.view()).toFloatArray();
            Pass entry = new Pass("entry points", program, box, front).cull(Pass.Cull.BACK);
            Pass exit = new Pass("exit points", program, box, back).cull(Pass.Cull.FRONT);
            entry.uniforms().setMatrix("modelViewProjection", mvp);
            exit.uniforms().setMatrix("modelViewProjection", mvp);
            Effect effect = new Effect().add(entry).add(exit);
            effect.setDebug(true);
            effect.render(gl);
            return new BufferedImage[] {front.readImage(gl, 0, false), back.readImage(gl, 0, false)};
        } finally {
            front.dispose(gl);
            back.dispose(gl);
            program.dispose(gl);
            box.dispose(gl);
        }
    }
}
