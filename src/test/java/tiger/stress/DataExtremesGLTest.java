package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.stress.StressVolumes.filled;
import static tiger.stress.StressVolumes.random;
import static tiger.stress.StressVolumes.withExtremes;
import static tiger.volume.VoxelType.FLOAT32;
import static tiger.volume.VoxelType.INT16;
import static tiger.volume.VoxelType.UINT16;
import static tiger.volume.VoxelType.UINT8;

import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLObjectCounter;
import tiger.core.GLTestContext;
import tiger.core.Texture3D;
import tiger.render.CompositingMode;
import tiger.render.RenderSettings;
import tiger.render.TestTransferFunctions;
import tiger.render.VolumeTexture;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * Volumes at their extremes against the reference: one voxel, plates and rods one voxel thick, odd row lengths, a
 * constant volume, 16-bit data over its full range, signed CT values, floats of huge and tiny magnitude, spacing
 * ratios of 100:1, and a volume at the GL size limit (and a clear error one voxel beyond it). Each is composited
 * with a 1D TF and, where the data's extremes matter, projected by MIP; every frame is held to the contract's
 * tolerance ({@link RenderComparison#CONTRACT_MAX}).
 */
@Tag("gl")
class DataExtremesGLTest {
    private static final RenderSettings COMPOSITE = RenderSettings.builder(48, 40)
            .transferFunction1D(TestTransferFunctions.ramp1D())
            .build();
    private static final RenderSettings MIP = COMPOSITE.toBuilder()
            .mode(CompositingMode.MIP)
            .transferFunction1D(null)
            .build();

    private record Case(String label, Volume volume, RenderSettings... settings) {}

    private static void assertAllMatch(List<Case> cases) throws Exception {
        GLTestContext.get().run(gl -> {
            for (Case c : cases) {
                for (RenderSettings s : c.settings()) {
                    String label = c.label() + ", " + s.mode().cliName()
                            + (s.valueRange() != null ? " over " + s.valueRange() : "");
                    System.out.println(GpuAndReference.compareOnce(gl, label, c.volume(), s)
                            .assertMatches());
                }
            }
            return null;
        });
    }

    @Test
    void degenerateShapesMatchTheReference() throws Exception {
        RenderSettings faint = COMPOSITE.toBuilder()
                .transferFunction1D(TestTransferFunctions.constant(0.8f, 0.4f, 0.2f, 0.1f))
                .build();
        assertAllMatch(List.of(
                new Case(
                        "1×1×1, value 1",
                        filled(FLOAT32, 1, 1, 1, (i, j, k) -> 1).build(),
                        COMPOSITE.toBuilder().valueRange(new ValueRange(0, 2)).build()),
                new Case(
                        "1×17×9 plate",
                        filled(FLOAT32, 1, 17, 9, random(1, 0, 1, false)).build(),
                        COMPOSITE),
                new Case("33×1×1 rod", filled(FLOAT32, 33, 1, 1, (i, j, k) -> i).build(), COMPOSITE),
                new Case(
                        "7×5×3 uint8, rows of 7 bytes",
                        filled(UINT8, 7, 5, 3, random(2, 0, 256, true)).build(),
                        COMPOSITE,
                        MIP),
                new Case(
                        "constant, v = 0 everywhere",
                        filled(FLOAT32, 8, 8, 8, (i, j, k) -> 3).build(),
                        faint),
                new Case(
                        "spacing 1:1:100",
                        filled(FLOAT32, 32, 32, 8, random(3, 0, 1, false))
                                .spacing(1, 1, 100)
                                .build(),
                        COMPOSITE),
                new Case(
                        "spacing 100:1:1",
                        filled(FLOAT32, 8, 32, 32, random(4, 0, 1, false))
                                .spacing(100, 1, 1)
                                .build(),
                        COMPOSITE)));
    }

    @Test
    void extremeValuesMatchTheReference() throws Exception {
        assertAllMatch(List.of(
                new Case(
                        "uint16 over 0…65535, both present",
                        filled(UINT16, 9, 10, 11, withExtremes(0, 65535, random(5, 0, 65536, true)))
                                .build(),
                        COMPOSITE,
                        MIP),
                new Case(
                        "int16 CT −1024…3071",
                        filled(INT16, 9, 10, 11, withExtremes(-1024, 3071, random(6, -1024, 3072, true)))
                                .build(),
                        COMPOSITE,
                        MIP,
                        COMPOSITE.toBuilder()
                                .valueRange(new ValueRange(-200, 400))
                                .build()),
                new Case(
                        "float ±1e30",
                        filled(FLOAT32, 9, 10, 11, random(7, -1e30, 1e30, false))
                                .build(),
                        COMPOSITE,
                        MIP),
                new Case(
                        "float 0…1e-30",
                        filled(FLOAT32, 9, 10, 11, random(8, 0, 1e-30, false)).build(),
                        COMPOSITE,
                        MIP)));
    }

    @Test
    void floatsAtTheEndsOfTheirRangeMatchTheReference() throws Exception {
        double max = Float.MAX_VALUE;
        assertAllMatch(List.of(
                new Case(
                        "float ±3.4e38",
                        filled(FLOAT32, 9, 10, 11, random(9, -max, max, false)).build(),
                        COMPOSITE,
                        MIP),
                new Case(
                        "float 0…1e-40 (subnormal)",
                        filled(FLOAT32, 9, 10, 11, random(10, 0, 1e-40, false)).build(),
                        COMPOSITE,
                        MIP)));
    }

    @Test
    void aVolumeAtTheSizeLimitRendersAndOneVoxelMoreIsAClearError() throws Exception {
        GLTestContext.get().run(gl -> {
            int max = Texture3D.maxSize(gl);
            Volume atLimit = StressVolumes.rodCube(max, random(11, 0, 1, false));
            RenderSettings s = COMPOSITE.toBuilder().size(16, 16).build();
            System.out.println(
                    GpuAndReference.compareOnce(gl, max + "×1×1", atLimit, s).assertMatches());
            int before = GLObjectCounter.of(gl).total();
            VolumeTexture beyond = new VolumeTexture(StressVolumes.rodCube(max + 1, (i, j, k) -> 0));
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> beyond.upload(gl));
            assertTrue(
                    e.getMessage().contains((max + 1) + "x1x1")
                            && e.getMessage().contains("GL_MAX_3D_TEXTURE_SIZE is " + max),
                    e.getMessage());
            assertEquals(before, GLObjectCounter.of(gl).total(), "the refused upload made no GL object");
            beyond.dispose(gl);
            return null;
        });
    }
}
