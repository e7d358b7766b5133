package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.core.PixelRect;
import tiger.math.Camera;
import tiger.math.Rgb;
import tiger.math.Vec3;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The ray pass draws only the pixels whose rays can reach the (cropped, occupied) box, and clears the rest to what
 * a missing ray writes. That must leave every image as it was, bit for bit in float, with the same samples: every
 * scheme, near and far cameras, perspective and orthographic, the eye inside the box, a crop box, a sparse TF that
 * narrows the box to its occupied blocks and a transparent one that leaves nothing to draw.
 */
@Tag("gl")
class FootprintGLTest {
    private static final int W = 96, H = 72;

    @Test
    void theFootprintChangesNoPixel() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        TransferFunctionImage ramp = TransferFunctionPresets.darkRampToWhite().bake(256);
        TransferFunctionImage band = TransferFunctionPresets.highBand().bake(256);
        TransferFunctionImage clear = TestTransferFunctions.constant(1, 1, 1, 0);
        List<RenderSettings> cases = new ArrayList<>();
        Camera[] cameras = {
            Camera.defaults(),
            Camera.defaults().withOrbit(60, -25, 7),
            Camera.defaults().withOrbit(10, 80, 2.2),
            Camera.defaults().withOrthographic(2.5).withOrbit(-40, 15, 3),
            Camera.defaults().withOrbit(30, 20, 0.2)
        };
        for (Camera camera : cameras) {
            RenderSettings.Builder b = RenderSettings.builder(W, H)
                    .camera(camera)
                    .background(new Rgb(0.2, 0.3, 0.4))
                    .transferFunction1D(ramp);
            for (CompositingMode mode : CompositingMode.values()) {
                RenderSettings.Builder m =
                        b.build().toBuilder().mode(mode).transferFunction1D(mode.isProjection() ? null : ramp);
                if (mode == CompositingMode.ISO)
                    m.isoSurfaces(List.of(new IsoSurface(0.5, new tiger.math.Rgba(1, 0.8, 0.6, 0.7))));
                cases.add(m.build());
            }
            cases.add(b.build().toBuilder().transferFunction1D(band).build());
            cases.add(b.build().toBuilder().transferFunction1D(clear).build());
            cases.add(b.build().toBuilder()
                    .transferFunction1D(ramp)
                    .clipping(Clipping.NONE.withCrop(new Vec3(0.1, 0.3, 0), new Vec3(0.6, 0.9, 0.7)))
                    .build());
        }
        List<String> differences = new ArrayList<>();
        int[] restricted = {0, 0};
        GLTestContext.get().run(gl -> {
            VolumeTexture texture = new VolumeTexture(ml);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            renderer.countRays(true);
            try {
                for (RenderSettings s : cases) {
                    renderer.useFootprint(false);
                    renderer.render(gl, s);
                    float[] whole = renderer.rgb(gl);
                    RayStatistics wholeStats = renderer.statistics(gl);
                    renderer.useFootprint(true);
                    renderer.render(gl, s);
                    float[] cut = renderer.rgb(gl);
                    PixelRect rect = renderer.footprint();
                    if (rect != null) restricted[0]++;
                    if (rect != null && rect.isEmpty()) restricted[1]++;
                    String label = s.mode().cliName() + " " + s.camera() + " " + rect;
                    if (!Arrays.equals(whole, cut)) differences.add(label + ": pixels differ");
                    if (!wholeStats.equals(renderer.statistics(gl))) differences.add(label + ": statistics differ");
                }
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
            return null;
        });
        assertTrue(
                differences.isEmpty(),
                differences.size() + " differences in " + cases.size() + " frames:\n" + String.join("\n", differences));
        // the far camera, the crop box, the band and the transparent TF draw less than the whole image
        assertTrue(
                restricted[0] >= cameras.length * 2, "frames drawn in part: " + restricted[0] + " of " + cases.size());
        assertEquals(cameras.length, restricted[1], "a transparent TF draws no pixel, from every camera");
    }
}
