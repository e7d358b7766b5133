package tiger.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.volume.GradientVolume;
import tiger.volume.OrientedAnatomy;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * The GPU renderer places a volume with an affine as the CPU reference does (docs/rendering.md section 7): oblique
 * and sheared affines, storage reversed and permuted, and avg152T1 turned obliquely, in the schemes the orientation
 * touches (OrientedScenes: the shading normal J^(−T)g, a world clip plane, the 2D TF's gradient magnitude, MIP,
 * isosurfaces), with and without empty-space skipping, and shaded with precomputed gradients. Tolerance: the contract's, RMSE 0.5/255 and max 3/255, and
 * llvmpipe's tight bound, RMSE 0.05/255 and max 1/255 ({@link ImageEvidence}; measured there: RMSE up to 0.009/255,
 * max 1/255); the maximum leaves out the rays whose sample count float32 cannot decide ({@link IllConditionedRays},
 * up to 3 of 9216). The screen footprint, whose corners go through {@code G}, changes no pixel.
 */
@Tag("gl")
class OrientedGLTest {
    private static final int SIZE = 96;

    @Test
    void obliqueShearedAndReorderedVolumesMatchTheReference() throws Exception {
        Map<String, Volume> volumes = new LinkedHashMap<>();
        Volume oblique = OrientedAnatomy.anatomy().withAffine(OrientedAnatomy.oblique());
        volumes.put("oblique", oblique);
        volumes.put("sheared", OrientedAnatomy.anatomy().withAffine(OrientedAnatomy.sheared()));
        volumes.put(
                "oblique, permuted and reversed",
                OrientedAnatomy.reordered(oblique, new int[] {2, 0, 1}, new boolean[] {true, false, true}));
        assertMatchReference(volumes);
    }

    @Test
    void avg152TurnedObliquelyMatchesTheReference() throws Exception {
        Volume avg = OrientedScenes.avg152(); // its RAS affine turned by the oblique one's 25 degrees
        Volume turned =
                avg.withAffine(OrientedAnatomy.oblique().times(avg.affine().orElseThrow()));
        assertMatchReference(Map.of("avg152T1 turned", turned));
    }

    private static void assertMatchReference(Map<String, Volume> volumes) throws Exception {
        StringBuilder measured = new StringBuilder();
        GLTestContext.get().run(gl -> {
            for (Map.Entry<String, Volume> v : volumes.entrySet()) {
                VolumeTexture texture = new VolumeTexture(v.getValue());
                texture.upload(gl);
                VolumeRenderer renderer = new VolumeRenderer(gl, texture);
                ReferenceRenderer reference = new ReferenceRenderer(v.getValue());
                try {
                    // the normal from the precomputed gradients too: the same G^(-T) after the texture's g
                    renderer.setGradients(gl, GradientVolume.compute(v.getValue(), ValueRange.of(v.getValue())));
                    Map<String, RenderSettings> frames = new LinkedHashMap<>();
                    OrientedScenes.cases(SIZE).forEach((name, s) -> {
                        frames.put(name, s);
                        frames.put(
                                name + ", skipping",
                                s.toBuilder().skipEmptySpace(true).build());
                    });
                    frames.put(
                            "ftb shaded, precomputed gradients",
                            frames.get("ftb shaded, clip plane").toBuilder()
                                    .gradientSource(GradientSource.PRECOMPUTED)
                                    .build());
                    for (Map.Entry<String, RenderSettings> f : frames.entrySet()) {
                        RenderSettings s = f.getValue();
                        String label = "oriented " + v.getKey() + ", " + f.getKey();
                        renderer.useFootprint(false);
                        renderer.render(gl, s);
                        float[] whole = renderer.rgb(gl);
                        renderer.useFootprint(true);
                        renderer.render(gl, s);
                        assertArrayEquals(whole, renderer.rgb(gl), label + ": the footprint changed pixels");
                        boolean[] excluded = IllConditionedRays.mask(v.getValue(), s);
                        ImageDifference d = ImageEvidence.assertMatchesReference(
                                label, renderer.image(gl), reference.render(s).toImage(), excluded);
                        measured.append(label + ": " + d + ", " + IllConditionedRays.count(excluded)
                                + " rays left out of the max\n");
                    }
                } finally {
                    renderer.dispose(gl);
                    texture.dispose(gl);
                }
            }
            return null;
        });
        System.out.print(measured);
    }
}
