package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.Framebuffer;
import tiger.core.GLObjectCounter;
import tiger.core.GLTestContext;
import tiger.core.TextureFormat;
import tiger.math.Camera;
import tiger.render.ImageDifference;
import tiger.render.RenderSettings;
import tiger.render.TestTransferFunctions;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * Cameras and viewports at their extremes against the reference: rays parallel to faces (the slab test's 0/0),
 * through edges and corners, the eye on a face, an edge or a corner, inside the box and at its centre, far away,
 * fields of view from 0.001° to 170°, orthographic views, viewports from 1×1 to odd and lopsided sizes, and what the
 * API does with a 0×0 one. Every frame is held to the contract's tolerance ({@link RenderComparison#CONTRACT_MAX}).
 */
@Tag("gl")
class GeometryExtremesGLTest {
    private static final Volume ML = SyntheticVolumes.marschnerLobb(17);
    private static final Camera C = Camera.defaults();
    /** The elevation at which the view direction of azimuth 45° is a diagonal of the cube: atan(1/√2). */
    private static final double DIAGONAL = Math.toDegrees(Math.atan(1 / Math.sqrt(2)));

    /** A camera and a viewport, 31×31 unless given: odd, so that the centre pixel's ray is the camera's axis. */
    private record Case(String label, Camera camera, int width, int height) {
        Case(String label, Camera camera) {
            this(label, camera, 31, 31);
        }
    }

    private static void assertAllMatch(List<Case> cases) throws Exception {
        GLTestContext.get().run(gl -> {
            GpuAndReference both = new GpuAndReference(gl, ML);
            try {
                for (Case c : cases) {
                    RenderSettings s = RenderSettings.builder(c.width(), c.height())
                            .camera(c.camera())
                            .transferFunction1D(TestTransferFunctions.ramp1D())
                            .build();
                    System.out.println(both.compare(gl, c.label(), s).assertMatches());
                }
            } finally {
                both.dispose(gl);
            }
            return null;
        });
    }

    @Test
    void extremeCamerasMatchTheReference() throws Exception {
        assertAllMatch(List.of(
                new Case(
                        "rays parallel to four faces (orthographic, straight on)",
                        C.withOrbit(0, 0, 3).withOrthographic(1)),
                new Case("centre row and column parallel to faces (perspective)", C.withOrbit(0, 0, 3)),
                new Case("straight down (elevation 90°)", C.withOrbit(0, 90, 3)),
                new Case("straight up (elevation −90°)", C.withOrbit(0, -90, 3)),
                new Case(
                        "centre column in through one edge, out through the opposite",
                        C.withOrbit(45, 0, 3).withOrthographic(2)),
                new Case(
                        "centre ray along the diagonal, corner to corner",
                        C.withOrbit(45, DIAGONAL, 3).withOrthographic(2)),
                new Case("eye on a face", C.withOrbit(0, 0, 0.5).withPerspective(120)),
                new Case(
                        "eye on a face, looking obliquely",
                        C.withOrbit(30, 20, 0.5).withPerspective(120)),
                new Case("eye on an edge", C.withOrbit(45, 0, Math.sqrt(0.5)).withPerspective(120)),
                new Case(
                        "eye on a corner",
                        C.withOrbit(45, DIAGONAL, Math.sqrt(0.75)).withPerspective(120)),
                new Case("eye inside", C.withOrbit(30, 20, 0.3).withPerspective(90)),
                new Case(
                        "eye at the centre (d = 1e-9)",
                        C.withOrbit(30, 20, 1e-9).withPerspective(90)),
                new Case(
                        "far away (d = 1000, box of a few pixels)",
                        C.withOrbit(30, 20, 1e3).withPerspective(0.1)),
                new Case("field of view 0.001°", C.withPerspective(1e-3)),
                new Case("field of view 170°", C.withPerspective(170)),
                new Case("orthographic", C.withOrthographic(1.2)),
                new Case("orthographic, view height 1e-6", C.withOrthographic(1e-6))));
    }

    @Test
    void extremeViewportsMatchTheReference() throws Exception {
        assertAllMatch(List.of(
                new Case("1×1", C, 1, 1),
                new Case("1×1 orthographic", C.withOrthographic(1.2), 1, 1),
                new Case("2×2", C, 2, 2),
                new Case("7×13", C, 7, 13),
                new Case("1×64", C, 1, 64),
                new Case("64×1, orthographic (the row crosses the box)", C.withOrthographic(0.02), 64, 1),
                new Case("333×3, orthographic", C.withOrthographic(0.01), 333, 3)));
    }

    @Test
    void aFarAwayEyeKeepsTheSamplePositions() throws Exception {
        assertAllMatch(List.of(
                new Case(
                        "d = 1e4, box filling the view",
                        C.withOrbit(30, 20, 1e4).withPerspective(fitting(1e4))),
                new Case(
                        "d = 1e6, box filling the view",
                        C.withOrbit(30, 20, 1e6).withPerspective(fitting(1e6))),
                new Case("d = 1e6, orthographic", C.withOrbit(30, 20, 1e6).withOrthographic(1.2))));
    }

    /** The field of view in which the box fills the image from distance {@code d}. */
    private static double fitting(double d) {
        return 2 * Math.toDegrees(Math.atan(0.6 / d));
    }

    @Test
    void aBoxSmallerThanTheRasterizersGridStillShows() throws Exception {
        assertAllMatch(List.of(
                new Case("field of view 179.99°", C.withPerspective(179.99)),
                new Case("orthographic, view height 1e6", C.withOrthographic(1e6))));
    }

    @Test
    void raysInTheFacePlanesAgree() throws Exception {
        // 6 rows over a view of height 1.2: the rows' rays at y = ±0.5 run in the top and bottom faces
        assertAllMatch(List.of(new Case(
                "rows and columns in the faces' planes", C.withOrbit(0, 0, 3).withOrthographic(1.2), 6, 6)));
    }

    @Test
    void aZeroSizedViewportIsRefusedAndTheRendererCarriesOn() throws Exception {
        RenderSettings s = RenderSettings.builder(32, 32)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        for (int[] size : new int[][] {{0, 0}, {0, 32}, {32, 0}, {-1, 1}}) {
            IllegalArgumentException e = assertThrows(
                    IllegalArgumentException.class,
                    () -> s.toBuilder().size(size[0], size[1]).build());
            assertTrue(e.getMessage().contains(size[0] + "x" + size[1]), e.getMessage());
            assertThrows(IllegalArgumentException.class, () -> C.ray(0, 0, size[0], size[1]));
        }
        GLTestContext.get().run(gl -> {
            int before = GLObjectCounter.of(gl).total();
            Framebuffer target = new Framebuffer("resized", false, TextureFormat.RGBA8);
            try {
                target.resize(gl, 5, 3);
                IllegalArgumentException e =
                        assertThrows(IllegalArgumentException.class, () -> target.resize(gl, 0, 0));
                assertTrue(e.getMessage().contains("0x0"), e.getMessage());
                assertEquals(5, target.width(), "a refused resize keeps the storage it had");
                assertEquals(5 * 3 * 4, target.readFloats(gl, 0).length);
            } finally {
                target.dispose(gl);
            }
            GpuAndReference both = new GpuAndReference(gl, ML);
            try {
                BufferedImage first =
                        both.compare(gl, "32×32", s).assertMatches().gpu();
                both.compare(gl, "1×1", s.toBuilder().size(1, 1).build()).assertMatches();
                BufferedImage again =
                        both.compare(gl, "32×32 again", s).assertMatches().gpu();
                assertEquals(0, ImageDifference.of(first, again).max(), "down to 1×1 and back renders the same");
            } finally {
                both.dispose(gl);
            }
            assertEquals(before, GLObjectCounter.of(gl).total(), "every GL object freed");
            return null;
        });
    }
}
