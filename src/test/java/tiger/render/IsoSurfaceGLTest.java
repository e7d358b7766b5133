package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.math.Rgba;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * Isosurfaces (docs/rendering.md section 5, {@code iso}) on the GPU against the CPU reference on Marschner–Lobb 41³,
 * CThead and the engine: one to four surfaces, shaded and not, cropped and clipped. Both renderers find the same hits
 * between the same samples and interpolate them alike, so they differ by float32 rounding of the values, the hit
 * fractions and the shading. Tolerance: the contract's RMSE 0.5/255 and max 3/255 (the max leaving out the rays
 * whose sample count float32 cannot decide, {@link IllConditionedRays}), and the bound measured here.
 */
@Tag("gl")
class IsoSurfaceGLTest {
    private static final int SIZE = 256;
    private static final IsoSurface LOW = new IsoSurface(0.3, new Rgba(0.4, 0.6, 1, 0.35));
    private static final IsoSurface MIDDLE = new IsoSurface(0.5, new Rgba(1, 0.8, 0.5, 0.6));
    private static final IsoSurface HIGH =
            new IsoSurface(0.7, new Rgba(1, 0.88, 0.68, 1)); // no channel at a half: 255·c rounds alike in float
    private static final IsoSurface TOP = new IsoSurface(0.85, new Rgba(0.9, 0.3, 0.2, 0.8));

    @Test
    void isosurfacesMatchTheReference() throws Exception {
        double worstRmse = 0;
        int worstMax = 0;
        for (Volume v :
                new Volume[] {SyntheticVolumes.marschnerLobb(), RealDataGLTest.cthead(), RealDataGLTest.engine()}) {
            ReferenceRenderer reference = new ReferenceRenderer(v);
            RenderSettings iso = RenderSettings.builder(SIZE, SIZE)
                    .mode(CompositingMode.ISO)
                    .isoSurfaces(List.of(MIDDLE))
                    .build();
            List<RenderSettings> cases = List.of(
                    iso,
                    iso.toBuilder().shading(Shading.DEFAULT).build(),
                    iso.toBuilder().isoSurfaces(List.of(LOW, HIGH)).build(),
                    iso.toBuilder()
                            .isoSurfaces(List.of(HIGH, LOW, MIDDLE, TOP))
                            .shading(Shading.DEFAULT)
                            .build(),
                    iso.toBuilder()
                            .isoSurfaces(List.of(LOW, HIGH))
                            .shading(Shading.DEFAULT)
                            .clipping(ClippingGLTest.BOTH)
                            .build());
            String[] names = {
                "one surface",
                "one surface shaded",
                "two surfaces",
                "four surfaces shaded",
                "two surfaces shaded, cropped and clipped"
            };
            List<ClippingGLTest.Frame> gpu = ClippingGLTest.frames(v, cases);
            for (int i = 0; i < cases.size(); i++) {
                RenderSettings s = cases.get(i);
                boolean[] ill = IllConditionedRays.mask(v, s);
                ImageDifference d = ImageDifference.of(
                        gpu.get(i).image(), reference.render(s).toImage(), ill);
                String label = v + ", " + names[i];
                System.out.println(label + ": " + d + " (max over all but " + IllConditionedRays.count(ill) + " rays)");
                assertTrue(VolumeRendererGLTest.nonBlank(gpu.get(i).image()), label + " shows a surface");
                assertTrue(d.rmse() <= 0.5 && d.max() <= 3, label + ": " + d);
                worstRmse = Math.max(worstRmse, d.rmse());
                worstMax = Math.max(worstMax, d.max());
            }
        }
        System.out.printf("isosurfaces, worst over all cases: RMSE %.4f/255, max %d/255%n", worstRmse, worstMax);
        // measured RMSE 0.006/255 and max 1/255, as the composites: float32 rounding of the same hits
        assertTrue(worstRmse <= 0.02 && worstMax <= 1, "isosurfaces keep the composites' agreement");
    }

    /**
     * Blocks whose values (with the trilinear margin) hold no iso-value are leapt over, and the image stays the same
     * bit for bit: only the sample pairs at either end of a leap can hold a hit, and the walk reads those.
     */
    @Test
    void leapsOverBlocksWithoutAnIsoValueChangeNothing() throws Exception {
        for (Volume v : new Volume[] {RealDataGLTest.engine(), RealDataGLTest.cthead()}) {
            RenderSettings on = RenderSettings.builder(SIZE, SIZE)
                    .mode(CompositingMode.ISO)
                    .isoSurfaces(List.of(HIGH, TOP))
                    .shading(Shading.DEFAULT)
                    .build();
            List<RenderSettings> cases = new ArrayList<>();
            for (Clipping c : new Clipping[] {Clipping.NONE, ClippingGLTest.BOTH}) {
                cases.add(on.toBuilder().clipping(c).build());
                cases.add(on.toBuilder().clipping(c).skipEmptySpace(false).build());
            }
            List<ClippingGLTest.Frame> f = ClippingGLTest.frames(v, cases);
            for (int i = 0; i < cases.size(); i += 2) {
                ImageDifference d =
                        ImageDifference.of(f.get(i).image(), f.get(i + 1).image());
                double leaping = (double) f.get(i).statistics().samples() / (SIZE * SIZE);
                double leaps = (double) f.get(i).statistics().leaps() / (SIZE * SIZE);
                double walking = (double) f.get(i + 1).statistics().samples() / (SIZE * SIZE);
                // the statistics count the walk's samples; each leap reads up to two more, and the ray's end one
                double reads = leaping + 2 * leaps + 1;
                String label = v + (i == 0 ? "" : ", cropped and clipped");
                System.out.printf(
                        "%s: leaps on against off %s; samples per ray %.1f (%.2f leaps, at most %.1f reads) against %.1f: "
                                + "%.1fx fewer samples, at least %.1fx fewer reads%n",
                        label, d, leaping, leaps, reads, walking, walking / leaping, walking / reads);
                assertTrue(f.get(i).skipped() && !f.get(i + 1).skipped(), label + ": leaps on, then off");
                assertEquals(0, d.max(), label + ": " + d);
                assertTrue(reads < walking / 2, label + ": leaps save reads");
            }
        }
    }
}
