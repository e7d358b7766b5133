package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.examples.ColourCubeMesh;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Vec3;
import tiger.volume.OrientedAnatomy;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * Opaque geometry (docs/rendering.md section 8) on the GPU against the CPU reference: a colour-faced cube mesh
 * rasterized inside Marschner–Lobb 41³, the engine and blobs placed by an oblique affine (section 7), perspective and orthographic, against the reference given the
 * cube's exact surface ({@link ColourCubeSurfaces}). The GPU turns each pixel's float depth back into the ray's
 * parameter, so the two differ by float32 rounding as without geometry: held to the contract's bound and
 * llvmpipe's tight one ({@link ImageEvidence}). The max leaves out two kinds of ill-conditioned rays and says how
 * many: those whose sample count float32 cannot decide ({@link IllConditionedRays}, with the segment ending at the
 * cube), and those passing within 1/129 pixel of the cube's silhouette, where the rasterizer's sub-pixel snapping
 * (1/256 pixel on llvmpipe) decides coverage, not the exact edge.
 */
@Tag("gl")
class OpaqueGeometryGLTest {
    private static final int SIZE = 160;
    private static final ColourCubeMesh CUBE =
            new ColourCubeMesh(new Vec3(0.05, -0.04, 0.08), new Vec3(0.16, 0.12, 0.1));
    /**
     * llvmpipe's bound here: the cube's colour is the rasterizer's interpolated vertex colour, off the exact one by
     * enough that a smooth face rounds to the neighbouring 8-bit level on some of its pixels (measured RMSE up to
     * 0.115/255, max 1/255), more than the ray pass's rounding alone (ImageEvidence's 0.05).
     */
    private static final double LLVMPIPE_RMSE = 0.25;

    @Test
    void aCubeInsideTheVolumeMatchesTheReference() throws Exception {
        Camera oblique = Camera.defaults().withOrbit(120, -25, 2.6).withOrthographic(1.1);
        // and Marschner–Lobb placed by an oblique affine (section 7): the geometry's t is the world's in its box frame
        // too
        List<Volume> volumes = List.of(
                SyntheticVolumes.marschnerLobb(),
                RealDataGLTest.engine(),
                OrientedAnatomy.anatomy().withAffine(OrientedAnatomy.oblique()));
        double worstRmse = 0;
        int worstMax = 0;
        for (Volume v : volumes) {
            List<RenderSettings> cases = List.of(
                    RenderSettings.builder(SIZE, SIZE)
                            .transferFunction1D(TestTransferFunctions.ramp1D())
                            .build(),
                    RenderSettings.builder(SIZE, SIZE)
                            .transferFunction1D(TestTransferFunctions.ramp1D())
                            .shading(Shading.DEFAULT)
                            .camera(oblique)
                            .build(),
                    RenderSettings.builder(SIZE, SIZE)
                            .mode(CompositingMode.BACK_TO_FRONT)
                            .transferFunction2D(TestTransferFunctions.boundaries2D())
                            .background(new tiger.math.Rgb(0.2, 0.3, 0.4))
                            .camera(Camera.defaults().withOrbit(-40, 35, 2.8))
                            .build(),
                    RenderSettings.builder(SIZE, SIZE)
                            .mode(CompositingMode.AIP)
                            .camera(oblique)
                            .build());
            String[] names = {"ftb perspective", "ftb shaded orthographic", "btf 2D perspective", "aip orthographic"};
            List<BufferedImage[]> gpu = render(v, cases);
            ReferenceRenderer reference = new ReferenceRenderer(v);
            ColourCubeSurfaces surfaces = new ColourCubeSurfaces(CUBE);
            for (int i = 0; i < cases.size(); i++) {
                RenderSettings s = cases.get(i);
                boolean[] ill = IllConditionedRays.mask(v, s, surfaces);
                int sampleCount = IllConditionedRays.count(ill);
                int silhouette = ColourCubeSurfaces.addSilhouette(ill, s, surfaces);
                String label = v + ", geometry, " + names[i];
                ImageDifference d = ImageEvidence.assertMatchesReference(
                        label,
                        gpu.get(i)[0],
                        reference.render(s, surfaces).toImage(),
                        ill,
                        LLVMPIPE_RMSE,
                        ImageEvidence.LLVMPIPE_MAX);
                System.out.println(label + ": " + d + " (max over all but " + sampleCount
                        + " rays of undecidable sample count and " + silhouette + " at the silhouette)");
                worstRmse = Math.max(worstRmse, d.rmse());
                worstMax = Math.max(worstMax, d.max());
                ImageDifference cut = ImageDifference.of(gpu.get(i)[0], gpu.get(i)[1]);
                assertTrue(cut.max() > 20, label + ": the cube shows, " + cut);
            }
        }
        System.out.printf("geometry, worst over all cases: RMSE %.4f/255, max %d/255%n", worstRmse, worstMax);
    }

    /**
     * Pixels known without the reference: through a transparent volume every pixel the cube covers is the cube's exact
     * colour, 8-bit for 8-bit, and opaque, and the rest the background, transparent; and a ray that misses the cube
     * gives the pixel it gives without geometry, bit for bit (the silhouette's pixels left out).
     */
    @Test
    void raysThatMissTheMeshAreUnchangedAndAnEmptyVolumeShowsTheMesh() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb();
        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.constant(1, 1, 1, 0)) // transparent: only the cube shows
                .build();
        RenderSettings seen =
                s.toBuilder().transferFunction1D(TestTransferFunctions.ramp1D()).build();
        List<BufferedImage[]> gpu = render(v, List.of(s, seen));
        ColourCubeSurfaces surfaces = new ColourCubeSurfaces(CUBE);
        boolean[] ill = new boolean[SIZE * SIZE];
        ColourCubeSurfaces.addSilhouette(ill, s, surfaces);
        int cube = 0;
        for (int py = 0; py < SIZE; py++) {
            for (int px = 0; px < SIZE; px++) {
                if (ill[py * SIZE + px]) continue;
                OpaqueSurfaces.Hit hit = surfaces.hit(s.camera().ray(px, py, SIZE, SIZE));
                int expected = hit == null ? 0 : ColourCubeSurfaces.rgb8(hit.colour());
                assertEquals(
                        expected, gpu.get(0)[0].getRGB(px, py) & 0xFFFFFF, "transparent volume at " + px + "," + py);
                if (hit == null) {
                    assertEquals(
                            gpu.get(1)[1].getRGB(px, py),
                            gpu.get(1)[0].getRGB(px, py),
                            "a ray that misses the cube at " + px + "," + py);
                } else {
                    cube++;
                }
            }
        }
        assertTrue(cube > SIZE * SIZE / 40, "the cube covers " + cube + " pixels");
    }

    /**
     * A mesh that moves with the box ({@link GeometryFrame#model()}): under an orthographic camera, moving box and cube
     * by 0.3 along the view direction and 3 pixels to the right shifts the picture 3 pixels to the right and changes
     * nothing else, so the depth's conversion to the ray's t holds in the moved box's frame too: up to float rounding
     * of the moved rays (measured RMSE 0.006/255, max 1/255; held to llvmpipe's RMSE and the contract's max).
     */
    @Test
    void aMeshMovingWithTheBoxMovesThePicture() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb();
        Camera camera = Camera.defaults().withOrthographic(1.1);
        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .camera(camera)
                .build();
        int shift = 3;
        Vec3 offset = camera.forward().times(0.3).plus(camera.right().times(shift * camera.viewHeight() / SIZE));
        BufferedImage[] images = GLTestContext.get().call(gl -> {
            VolumeTexture texture = new VolumeTexture(v);
            OpaqueGeometry geometry = new OpaqueGeometry();
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                BufferedImage[] out = new BufferedImage[2];
                Mat4[] models = {Mat4.identity(), Mat4.translation(offset)};
                for (int i = 0; i < 2; i++) {
                    renderer.setModelMatrix(models[i]);
                    geometry.draw(gl, s, models[i], CUBE);
                    renderer.setGeometry(geometry);
                    renderer.render(gl, s);
                    out[i] = renderer.image(gl);
                }
                return out;
            } finally {
                renderer.dispose(gl);
                CUBE.dispose(gl);
                geometry.dispose(gl);
                texture.dispose(gl);
            }
        });
        BufferedImage still = images[0].getSubimage(0, 0, SIZE - shift, SIZE),
                moved = images[1].getSubimage(shift, 0, SIZE - shift, SIZE);
        ImageDifference d = ImageDifference.of(copy(still), copy(moved));
        System.out.println(
                "box and cube moved " + shift + " pixels and along the view, against the shifted picture: " + d);
        assertTrue(d.rmse() <= ImageEvidence.LLVMPIPE_RMSE && d.max() <= ImageEvidence.CONTRACT_MAX, d.toString());
    }

    private static BufferedImage copy(BufferedImage part) {
        BufferedImage out = new BufferedImage(part.getWidth(), part.getHeight(), BufferedImage.TYPE_INT_RGB);
        out.getGraphics().drawImage(part, 0, 0, null);
        return out;
    }

    /** Geometry drawn for another camera or size is refused, rather than cutting the rays in the wrong places. */
    @Test
    void geometryOfAnotherFrameIsRefused() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb(17);
        RenderSettings s = RenderSettings.builder(32, 32)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        IllegalStateException e = assertThrows(
                IllegalStateException.class,
                () -> GLTestContext.get().run(gl -> {
                    VolumeTexture texture = new VolumeTexture(v);
                    OpaqueGeometry geometry = new OpaqueGeometry();
                    texture.upload(gl);
                    VolumeRenderer renderer = new VolumeRenderer(gl, texture);
                    try {
                        geometry.draw(gl, s, Mat4.identity(), CUBE);
                        renderer.setGeometry(geometry);
                        renderer.render(gl, s.toBuilder().size(40, 32).build());
                    } finally {
                        renderer.dispose(gl);
                        CUBE.dispose(gl);
                        geometry.dispose(gl);
                        texture.dispose(gl);
                    }
                    return null;
                }));
        assertTrue(e.getMessage().contains("draw it with the frame's settings"), e.getMessage());
    }

    /** Each case rendered with the cube, without it, and with it with alpha: {@code {with, without, alpha}}. */
    static List<BufferedImage[]> render(Volume v, List<RenderSettings> cases) throws Exception {
        return GLTestContext.get().call(gl -> {
            VolumeTexture texture = new VolumeTexture(v);
            OpaqueGeometry geometry = new OpaqueGeometry();
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                List<BufferedImage[]> images = new ArrayList<>();
                for (RenderSettings s : cases) {
                    geometry.draw(gl, s, Mat4.identity(), CUBE);
                    renderer.setGeometry(geometry);
                    renderer.render(gl, s);
                    BufferedImage with = renderer.image(gl), withAlpha = renderer.imageWithAlpha(gl);
                    renderer.setGeometry(null);
                    renderer.render(gl, s);
                    images.add(new BufferedImage[] {with, renderer.image(gl), withAlpha});
                }
                return images;
            } finally {
                renderer.dispose(gl);
                CUBE.dispose(gl);
                geometry.dispose(gl);
                texture.dispose(gl);
            }
        });
    }
}
