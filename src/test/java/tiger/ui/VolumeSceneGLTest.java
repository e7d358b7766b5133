package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLObjectCounter;
import tiger.core.GLTestContext;
import tiger.examples.ColourCubeMesh;
import tiger.math.Mat4;
import tiger.math.Vec3;
import tiger.render.Clipping;
import tiger.render.ColourCubeSurfaces;
import tiger.render.HeadlessRenderer;
import tiger.render.ImageDifference;
import tiger.render.ImageEvidence;
import tiger.render.ReferenceRenderer;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.render.TestTransferFunctions;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The view's scene keeps one renderer across volumes: after a 1D-TF and a 2D-TF frame of one volume, a 1D-TF frame
 * of another holds both compiled raycast programs still (a new renderer would hold the 1D one only), shows exactly
 * what {@link HeadlessRenderer} shows of that volume (same code, driver and route), and disposing the scene frees
 * every GL object it made.
 */
@Tag("gl")
class VolumeSceneGLTest {
    private static final int SIZE = 64;

    @Test
    void aNewVolumeKeepsTheCompiledVariantsAndRendersAsAFreshRenderer() {
        Volume first = SyntheticVolumes.marschnerLobb(17), second = SyntheticVolumes.sphere(24, 0.4);
        RenderSettings ramp = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        RenderSettings boundaries = RenderSettings.builder(SIZE, SIZE)
                .transferFunction2D(TestTransferFunctions.boundaries2D())
                .build();
        BufferedImage shown = GLTestContext.get().call(gl -> {
            GLObjectCounter counter = GLObjectCounter.of(gl);
            int before = counter.total();
            VolumeScene scene = new VolumeScene();
            scene.render(gl, request(first, ramp), ramp);
            scene.render(gl, request(first, boundaries), boundaries);
            int programs = counter.live(GLObjectCounter.Kind.PROGRAM);
            BufferedImage image = scene.render(gl, request(second, ramp), ramp);
            assertEquals(programs, counter.live(GLObjectCounter.Kind.PROGRAM), "programs after the swap: " + counter);
            scene.dispose(gl);
            assertEquals(before, counter.total(), "GL objects after dispose: " + counter);
            return image;
        });
        try (HeadlessRenderer oneShot = HeadlessRenderer.open(second)) {
            assertEquals(
                    0, ImageDifference.of(oneShot.image(ramp), shown).max(), "the second volume as a fresh renderer");
        }
    }

    /**
     * The host's meshes: the scene paints them into each frame (a reduced progressive frame at its own size), the
     * picture is the reference's with the cube's exact surface, within the contract's and llvmpipe's bounds, turning
     * them off gives the plain picture back bit for bit, and disposing the scene frees the painter's GL objects too.
     */
    @Test
    void theHostsMeshesArePaintedIntoEachFrameAndFreedWithTheScene() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb();
        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        RenderSettings reduced = s.toBuilder().size(SIZE / 2, SIZE / 2).build();
        ColourCubeMesh cube = new ColourCubeMesh(new Vec3(0.05, 0, 0.1), new Vec3(0.2, 0.15, 0.1));
        FrameRequest withCube = new FrameRequest(v, null, null, Mat4.identity(), s, cube, 1);
        BufferedImage[] images = GLTestContext.get().call(gl -> {
            GLObjectCounter counter = GLObjectCounter.of(gl);
            int before = counter.total();
            VolumeScene scene = new VolumeScene();
            BufferedImage plain = scene.render(gl, request(v, s), s);
            BufferedImage cut = scene.render(gl, withCube, s);
            scene.render(gl, withCube, reduced);
            BufferedImage again = scene.render(gl, withCube, s);
            BufferedImage off = scene.render(gl, request(v, s), s);
            scene.render(gl, withCube, s);
            scene.dispose(gl);
            assertEquals(before, counter.total(), "GL objects after dispose: " + counter);
            return new BufferedImage[] {plain, cut, again, off};
        });
        ColourCubeSurfaces surfaces = new ColourCubeSurfaces(cube);
        boolean[] silhouette = new boolean[SIZE * SIZE];
        ColourCubeSurfaces.addSilhouette(silhouette, s, surfaces);
        ImageEvidence.assertMatchesReference(
                "view scene with a cube",
                images[1],
                new ReferenceRenderer(v).render(s, surfaces).toImage(),
                silhouette);
        assertTrue(ImageDifference.of(images[0], images[1]).max() > 20, "the cube shows");
        assertEquals(0, ImageDifference.of(images[1], images[2]).max(), "after a reduced frame, the same picture");
        assertEquals(0, ImageDifference.of(images[0], images[3]).max(), "without the meshes, the plain picture");
    }

    /**
     * A final frame rendered in bands of rows is the one-shot render, bit for bit (each ray is its own pixel's): in
     * bands of the fewest rows, {@value FrameBudget#MIN_TILE_ROWS}, the last one shorter, with the ray pass also
     * scissored to the volume's footprint (skipping, the default), shaded and jittered, cut by a crop box, and with a
     * 2D TF. Between every two bands the scene asks whether to go on; told to stop, it returns no image, and the same
     * request rendered again afterwards is exact too (the bands already drawn are not taken for the whole frame).
     */
    @Test
    void aFinalFrameInBandsIsTheOneShotRenderAndCanBeAbandoned() {
        int size = 72, bands = (size + FrameBudget.MIN_TILE_ROWS - 1) / FrameBudget.MIN_TILE_ROWS; // 5, the last 8 rows
        Volume v = SyntheticVolumes.marschnerLobb();
        RenderSettings ramp = RenderSettings.builder(size, size)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        List<RenderSettings> settings = List.of(
                ramp,
                ramp.toBuilder()
                        .shading(Shading.DEFAULT)
                        .jitter(true)
                        .clipping(new Clipping(new Vec3(0.1, 0, 0.2), new Vec3(1, 0.7, 1), List.of()))
                        .build(),
                ramp.toBuilder()
                        .transferFunction2D(TestTransferFunctions.boundaries2D())
                        .build());
        // a budget no band holds: every band has the fewest rows
        FrameBudget budget = new FrameBudget(1e-3);
        budget.measuredBands(ramp, size, 1);
        assertEquals(FrameBudget.MIN_TILE_ROWS, budget.tileRows(ramp));
        int[] asked = {0};
        List<BufferedImage> banded = new ArrayList<>();
        GLTestContext.get().run(gl -> {
            VolumeScene scene = new VolumeScene();
            try {
                for (RenderSettings s : settings) {
                    asked[0] = 0;
                    banded.add(scene.renderTiled(gl, request(v, s), budget, () -> ++asked[0] < 0));
                    assertEquals(bands - 1, asked[0], "asked between every two bands");
                }
                RenderSettings last = settings.get(1).toBuilder().seed(7).build();
                asked[0] = 0;
                assertNull(scene.renderTiled(gl, request(v, last), budget, () -> ++asked[0] > 0), "abandoned");
                assertEquals(1, asked[0], "abandoned after the first band");
                banded.add(scene.renderTiled(gl, request(v, last), budget, () -> false));
                banded.add(scene.render(gl, request(v, last), last));
            } finally {
                scene.dispose(gl);
            }
            return null;
        });
        try (HeadlessRenderer oneShot = HeadlessRenderer.open(v)) {
            for (int i = 0; i < settings.size(); i++) {
                assertEquals(
                        0,
                        ImageDifference.of(oneShot.image(settings.get(i)), banded.get(i))
                                .max(),
                        "in bands, settings " + i);
            }
            BufferedImage exact =
                    oneShot.image(settings.get(1).toBuilder().seed(7).build());
            assertEquals(0, ImageDifference.of(exact, banded.get(3)).max(), "in bands after the abandoned frame");
            assertEquals(0, ImageDifference.of(exact, banded.get(4)).max(), "whole after the bands");
        }
    }

    private static FrameRequest request(Volume v, RenderSettings s) {
        return new FrameRequest(v, null, null, Mat4.identity(), s, null, 0);
    }
}
