package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLObjectCounter;
import tiger.core.GLTestContext;
import tiger.math.Mat4;
import tiger.render.HeadlessRenderer;
import tiger.render.ImageDifference;
import tiger.render.RenderSettings;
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

    private static FrameRequest request(Volume v, RenderSettings s) {
        return new FrameRequest(v, null, Mat4.identity(), s);
    }
}
