package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.examples.ColourCubeMesh;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Rgb;
import tiger.math.Vec3;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.GradientVolume;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * A frame is never another setting's picture. The renderer keeps a cached pass per shader variant, all drawing into
 * one target; rendering A, then B, then A again must give A's image the third time, bit for bit in float, for every
 * ordered pair of settings that differ in what selects a variant or its state: the scheme, 1D/2D/no TF, the TF as
 * pieces or as a texture, the classification and its table's TF and step, shading, jitter, empty-space skipping, the gradient source, the image size and the camera;
 * and opaque geometry on, off and redrawn.
 * Before the toolkit's pass rule asked who drew into the target last, AIP–MIP–AIP returned the MIP image.
 */
@Tag("gl")
class StaleFrameGLTest {
    private static final int SIZE = 40;

    @Test
    void returningToASettingShowsItsOwnImage() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        Map<String, RenderSettings> settings = settings();
        GradientVolume gradients = GradientVolume.compute(ml, ValueRange.of(ml));
        List<String> failures = new ArrayList<>();
        int[] triples = {0};
        GLTestContext.get().run(gl -> {
            VolumeTexture texture = new VolumeTexture(ml);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                renderer.setGradients(gl, gradients);
                Map<String, float[]> alone = new LinkedHashMap<>();
                Map<String, RaycastVariant> variants = new LinkedHashMap<>();
                for (Map.Entry<String, RenderSettings> e : settings.entrySet()) {
                    renderer.render(gl, e.getValue());
                    alone.put(e.getKey(), renderer.rgb(gl));
                    variants.put(e.getKey(), renderer.variant());
                }
                assertTrue(variants.get("ftb skipping high band").emptySpaceSkipping(), "the high band leaps");
                assertTrue(!variants.get("ftb no skipping").emptySpaceSkipping());
                assertTrue(
                        variants.get("ftb 1D pieces").tfPieces() > 0,
                        "a ramp of control points is evaluated as pieces");
                assertEquals(0, variants.get("ftb 1D texture").tfPieces(), "a curve is fetched from the texture");
                for (String a : settings.keySet()) {
                    for (String b : settings.keySet()) {
                        if (a.equals(b)) continue;
                        renderer.render(gl, settings.get(a));
                        renderer.render(gl, settings.get(b));
                        float[] bImage = renderer.rgb(gl);
                        FrameAccount third = renderer.render(gl, settings.get(a));
                        float[] again = renderer.rgb(gl);
                        triples[0]++;
                        if (!Arrays.equals(alone.get(a), again)) {
                            failures.add(a + " after " + b
                                    + (Arrays.equals(bImage, again) ? " showed " + b + "'s image" : " differs")
                                    + " (passes run " + third.passesRun() + ")");
                        }
                    }
                }
                // the settings must really give different pictures, or the test above proves nothing for that pair
                assertNotAllEqual(alone);
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
            return null;
        });
        assertTrue(
                failures.isEmpty(),
                failures.size() + " of " + triples[0] + " A-B-A triples wrong:\n" + String.join("\n", failures));
    }

    /** An unchanged frame still runs no pass: the rule skips what it may. */
    @Test
    void anUnchangedFrameRunsNoPass() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        RenderSettings s = ramp();
        GLTestContext.get().run(gl -> {
            VolumeTexture texture = new VolumeTexture(ml);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                assertEquals(1, renderer.render(gl, s).passesRun());
                assertEquals(0, renderer.render(gl, s).passesRun(), "the same settings again");
                RenderSettings mip = s.toBuilder().mode(CompositingMode.MIP).build();
                assertEquals(1, renderer.render(gl, mip).passesRun());
                assertEquals(1, renderer.render(gl, s).passesRun(), "back to the first variant after another drew");
                assertEquals(0, renderer.render(gl, s).passesRun());
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
            return null;
        });
    }

    /**
     * Opaque geometry is an input with revisions: switching it on and off reruns the ray pass and gives each
     * picture back bit for bit, an unchanged mesh skips, and a redrawn mesh (another cube) reruns it.
     */
    @Test
    void geometryOnAndOffAndAChangedMeshRerunThePass() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        RenderSettings s = ramp();
        ColourCubeMesh first = new ColourCubeMesh(new Vec3(0, 0, 0.1), new Vec3(0.15, 0.15, 0.15)),
                second = new ColourCubeMesh(new Vec3(-0.1, 0.05, 0), new Vec3(0.2, 0.1, 0.12));
        GLTestContext.get().run(gl -> {
            VolumeTexture texture = new VolumeTexture(ml);
            OpaqueGeometry geometry = new OpaqueGeometry();
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                renderer.render(gl, s);
                float[] plain = renderer.rgb(gl);
                geometry.draw(gl, s, Mat4.identity(), first);
                renderer.setGeometry(geometry);
                assertEquals(1, renderer.render(gl, s).passesRun(), "geometry on");
                float[] withFirst = renderer.rgb(gl);
                assertEquals(0, renderer.render(gl, s).passesRun(), "the same mesh, not redrawn");
                geometry.draw(gl, s, Mat4.identity(), second);
                assertEquals(1, renderer.render(gl, s).passesRun(), "another mesh drawn");
                float[] withSecond = renderer.rgb(gl);
                renderer.setGeometry(null);
                assertEquals(1, renderer.render(gl, s).passesRun(), "geometry off");
                assertTrue(Arrays.equals(plain, renderer.rgb(gl)), "off again shows the plain picture");
                renderer.setGeometry(geometry);
                assertEquals(1, renderer.render(gl, s).passesRun(), "geometry on again");
                assertTrue(Arrays.equals(withSecond, renderer.rgb(gl)), "on again shows the mesh last drawn");
                assertTrue(!Arrays.equals(plain, withFirst) && !Arrays.equals(withFirst, withSecond));
            } finally {
                renderer.dispose(gl);
                first.dispose(gl);
                second.dispose(gl);
                geometry.dispose(gl);
                texture.dispose(gl);
            }
            return null;
        });
    }

    private static RenderSettings ramp() {
        return RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
    }

    private static void assertNotAllEqual(Map<String, float[]> images) {
        List<String> names = new ArrayList<>(images.keySet());
        for (int i = 0; i < names.size(); i++) {
            for (int j = i + 1; j < names.size(); j++) {
                float[] x = images.get(names.get(i)), y = images.get(names.get(j));
                if (x.length == y.length) {
                    assertTrue(!Arrays.equals(x, y), names.get(i) + " and " + names.get(j) + " render the same image");
                }
            }
        }
    }

    /** Settings that each select another variant or state of the one renderer. */
    private static Map<String, RenderSettings> settings() {
        RenderSettings.Builder base = RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TransferFunctionPresets.darkRampToWhite().bake(256));
        Map<String, RenderSettings> s = new LinkedHashMap<>();
        s.put("ftb 1D pieces", base.build());
        s.put(
                "ftb 1D texture",
                base.build().toBuilder()
                        .transferFunction1D(TestTransferFunctions.curved1D())
                        .build());
        s.put(
                "ftb 2D",
                base.build().toBuilder()
                        .transferFunction2D(TestTransferFunctions.boundaries2D())
                        .build());
        s.put(
                "ftb 2D precomputed",
                base.build().toBuilder()
                        .transferFunction2D(TestTransferFunctions.boundaries2D())
                        .gradientSource(GradientSource.PRECOMPUTED)
                        .build());
        s.put("ftb shaded", base.build().toBuilder().shading(Shading.DEFAULT).build());
        s.put("ftb jitter", base.build().toBuilder().jitter(true).build());
        // skipping leaves the picture as it was, so this one differs by its background to show a stale frame
        s.put(
                "ftb no skipping",
                base.build().toBuilder()
                        .transferFunction1D(TransferFunctionPresets.highBand().bake(256))
                        .skipEmptySpace(false)
                        .background(new Rgb(0, 0, 0.25))
                        .build());
        s.put(
                "ftb skipping high band",
                base.build().toBuilder()
                        .transferFunction1D(TransferFunctionPresets.highBand().bake(256))
                        .build());
        s.put(
                "btf",
                base.build().toBuilder().mode(CompositingMode.BACK_TO_FRONT).build());
        s.put(
                "mip grey",
                base.build().toBuilder()
                        .mode(CompositingMode.MIP)
                        .transferFunction1D(null)
                        .build());
        s.put("mip 1D", base.build().toBuilder().mode(CompositingMode.MIP).build());
        s.put(
                "aip grey",
                base.build().toBuilder()
                        .mode(CompositingMode.AIP)
                        .transferFunction1D(null)
                        .build());
        s.put(
                "minip grey",
                base.build().toBuilder()
                        .mode(CompositingMode.MINIP)
                        .transferFunction1D(null)
                        .build());
        s.put(
                "ftb other camera",
                base.build().toBuilder()
                        .camera(Camera.defaults().withOrbit(75, -10, 2.5))
                        .build());
        s.put(
                "ftb preintegrated",
                base.build().toBuilder()
                        .classification(Classification.PREINTEGRATED)
                        .build());
        // another TF and step: the table must be integrated again, and again for the first on the way back
        s.put(
                "btf preintegrated band step 1.5",
                base.build().toBuilder()
                        .mode(CompositingMode.BACK_TO_FRONT)
                        .transferFunction1D(TransferFunctionPresets.middleBand().bake(256))
                        .step(1.5)
                        .classification(Classification.PREINTEGRATED)
                        .build());
        s.put(
                "ftb other size",
                base.build().toBuilder().size(SIZE + 8, SIZE - 4).build());
        return s;
    }
}
