package tiger.examples;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.render.ColourCubeSurfaces;
import tiger.render.ImageDifference;
import tiger.render.ImageEvidence;
import tiger.render.OpaqueSurfaces;
import tiger.render.ReferenceRenderer;
import tiger.render.ReferenceResult;
import tiger.render.RenderSettings;
import tiger.volume.Volume;

/**
 * The geometry example renders headlessly to a PNG, and the engine is cut where the cube is: against the CPU reference
 * given the cube's exact surface, within the contract's tolerance and llvmpipe's (the max leaving out the rays at the
 * cube's silhouette, where rasterized coverage decides: {@link ColourCubeSurfaces#addSilhouette}); on many pixels the
 * cube is in front of all metal and the pixel is its colour exactly, and on many others metal in front of the cube
 * covers it.
 */
@Tag("gl")
class GeometryExampleGLTest {
    @Test
    void theCubeCutsTheEngine() throws Exception {
        Path png = Path.of("target/examples/geometry.png");
        Files.deleteIfExists(png);
        GeometryExample.main(new String[] {png.toString()});
        BufferedImage image = ImageIO.read(png.toFile());
        RenderSettings s = GeometryExample.settings();
        Volume engine = GeometryExample.engine();
        ColourCubeMesh cube = new ColourCubeMesh(GeometryExample.CUBE_CENTRE, GeometryExample.CUBE_HALF);
        OpaqueSurfaces surfaces = new ColourCubeSurfaces(cube);
        ReferenceResult reference = new ReferenceRenderer(engine).render(s, surfaces);
        int w = s.width(), h = s.height(), plain = 0, covered = 0;
        boolean[] silhouette = new boolean[w * h];
        int edges = ColourCubeSurfaces.addSilhouette(silhouette, s, surfaces);
        for (int py = 0; py < h; py++) {
            for (int px = 0; px < w; px++) {
                OpaqueSurfaces.Hit hit = surfaces.hit(s.camera().ray(px, py, w, h));
                if (hit == null || silhouette[py * w + px]) continue;
                int shown = image.getRGB(px, py) & 0xFFFFFF;
                if (shown == ColourCubeSurfaces.rgb8(hit.colour())) plain++;
                else if (distance(shown, ColourCubeSurfaces.rgb8(hit.colour())) > 60) covered++;
            }
        }
        ImageDifference d =
                ImageEvidence.assertMatchesReference("geometry example", image, reference.toImage(), silhouette);
        System.out.println("geometry example against the reference: " + d + " (max over all but " + edges
                + " rays at the silhouette); cube pixels in front of the metal " + plain + ", behind metal " + covered);
        assertTrue(plain > 500, "the cube shows its own colour where it is in front: " + plain + " pixels");
        assertTrue(covered > 500, "metal in front of the cube covers it: " + covered + " pixels");
    }

    /** The largest channel difference of two RGB pixels. */
    private static int distance(int a, int b) {
        int most = 0;
        for (int shift = 0; shift <= 16; shift += 8) {
            most = Math.max(most, Math.abs(((a >> shift) & 0xFF) - ((b >> shift) & 0xFF)));
        }
        return most;
    }
}
