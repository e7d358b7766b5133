package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.math.Rgb;
import tiger.tf.TransferFunctionImage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

class RenderSettingsTest {
    private static final TransferFunctionImage TF = TransferFunctionImage.fromRgba(1, 1, new float[] {1, 1, 1, 0.5f});

    @Test
    void defaultsAreTheContracts() {
        RenderSettings s =
                RenderSettings.builder(256, 128).transferFunction1D(TF).build();
        assertEquals(CompositingMode.FRONT_TO_BACK, s.mode());
        assertEquals(0.5, s.step());
        assertEquals(0.99, s.ertThreshold());
        assertTrue(s.earlyTermination());
        assertFalse(s.jitter());
        assertEquals(Rgb.BLACK, s.background());
        assertEquals(Camera.defaults(), s.camera());
        assertNull(s.valueRange());
        assertEquals(GradientSource.SHADER, s.gradientSource());
        assertFalse(s.needsGradient());
        assertEquals(Classification.MIDPOINT, s.classification());
        assertEquals(256, s.width());
        assertEquals(128, s.height());
    }

    @Test
    void thresholdOneDisablesEarlyTermination() {
        assertFalse(RenderSettings.builder(4, 4)
                .transferFunction1D(TF)
                .ertThreshold(1)
                .build()
                .earlyTermination());
        assertThrows(
                IllegalArgumentException.class,
                () -> RenderSettings.builder(4, 4)
                        .transferFunction1D(TF)
                        .ertThreshold(1.01)
                        .build());
    }

    @Test
    void compositingNeedsATransferFunctionAndProjectionsTakeAtMostA1DOne() {
        assertThrows(
                IllegalArgumentException.class,
                () -> RenderSettings.builder(4, 4).build());
        RenderSettings grey =
                RenderSettings.builder(4, 4).mode(CompositingMode.MIP).build();
        assertNull(grey.transferFunction1D());
        assertThrows(
                IllegalArgumentException.class,
                () -> RenderSettings.builder(4, 4)
                        .mode(CompositingMode.AIP)
                        .transferFunction2D(TF)
                        .build());
    }

    /** Pre-integration is defined for ftb and btf with a 1D TF only; elsewhere the error names the options. */
    @Test
    void preIntegrationIsRefusedWhereItIsNotDefined() {
        RenderSettings.Builder b =
                RenderSettings.builder(4, 4).transferFunction1D(TF).classification(Classification.PREINTEGRATED);
        assertTrue(b.build().isPreIntegrated());
        assertTrue(b.mode(CompositingMode.BACK_TO_FRONT).build().isPreIntegrated());
        for (RenderSettings.Builder wrong : new RenderSettings.Builder[] {
            b.build().toBuilder().mode(CompositingMode.MIP),
            b.build().toBuilder().shading(Shading.DEFAULT),
            b.build().toBuilder().jitter(true),
            b.build().toBuilder().transferFunction2D(TF)
        }) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, wrong::build);
            assertTrue(e.getMessage().contains("--classification preintegrated"), e.getMessage());
        }
        assertEquals(Classification.PREINTEGRATED, Classification.parse("PreIntegrated"));
        assertThrows(IllegalArgumentException.class, () -> Classification.parse("exact"));
    }

    @Test
    void settingOneTransferFunctionReplacesTheOther() {
        RenderSettings twoD = RenderSettings.builder(4, 4)
                .transferFunction1D(TF)
                .transferFunction2D(TF)
                .build();
        assertNull(twoD.transferFunction1D());
        assertTrue(twoD.needsGradient());
        RenderSettings oneD = twoD.toBuilder().transferFunction1D(TF).build();
        assertNull(oneD.transferFunction2D());
        assertEquals(twoD.toBuilder().build(), twoD);
    }

    @Test
    void rejectsBadValues() {
        assertThrows(
                IllegalArgumentException.class,
                () -> RenderSettings.builder(0, 4).transferFunction1D(TF).build());
        assertThrows(
                IllegalArgumentException.class,
                () -> RenderSettings.builder(4, 4)
                        .transferFunction1D(TF)
                        .step(0)
                        .build());
        assertThrows(
                IllegalArgumentException.class,
                () -> RenderSettings.builder(4, 4)
                        .transferFunction1D(TF)
                        .background(new Rgb(0, 1.5, 0))
                        .build());
    }

    @Test
    void rangeDefaultsToTheVolumesOwn() {
        Volume ramp = SyntheticVolumes.ramp(2, 2, 5, 2);
        RenderSettings s =
                RenderSettings.builder(4, 4).mode(CompositingMode.MIP).build();
        assertEquals(new ValueRange(0, 4), s.rangeFor(ramp));
        assertEquals(
                new ValueRange(1, 2),
                s.toBuilder().valueRange(new ValueRange(1, 2)).build().rangeFor(ramp));
    }

    @Test
    void commandLineNames() {
        for (CompositingMode mode : CompositingMode.values()) assertEquals(mode, CompositingMode.parse(mode.cliName()));
        assertEquals(CompositingMode.MINIP, CompositingMode.parse("MinIP"));
        assertEquals(
                List.of("ftb", "btf", "mip", "aip", "minip", "iso"),
                Arrays.stream(CompositingMode.values())
                        .map(CompositingMode::cliName)
                        .collect(Collectors.toList()));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> CompositingMode.parse("dvr"));
        assertTrue(e.getMessage().contains("dvr"));
        assertEquals(GradientSource.PRECOMPUTED, GradientSource.parse("precomputed"));
        assertEquals(GradientSource.SHADER, GradientSource.parse("shader"));
        assertThrows(IllegalArgumentException.class, () -> GradientSource.parse("sobel"));
    }

    @Test
    void isoTakesOneToFourSurfacesAndNoTransferFunction() {
        IsoSurface s = new IsoSurface(0.5, new tiger.math.Rgba(1, 1, 1, 1));
        RenderSettings iso = RenderSettings.builder(4, 4)
                .mode(CompositingMode.ISO)
                .isoSurfaces(List.of(s))
                .build();
        assertNull(iso.transferFunction1D());
        IllegalArgumentException none = assertThrows(
                IllegalArgumentException.class,
                () -> RenderSettings.builder(4, 4).mode(CompositingMode.ISO).build());
        assertTrue(none.getMessage().contains("--iso VALUE R G B A"), none.getMessage());
        assertThrows(
                IllegalArgumentException.class,
                () -> iso.toBuilder()
                        .isoSurfaces(java.util.Collections.nCopies(5, s))
                        .build());
        IllegalArgumentException value =
                assertThrows(IllegalArgumentException.class, () -> new IsoSurface(1.5, s.colour()));
        assertTrue(value.getMessage().contains("[0, 1]"), value.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new IsoSurface(0.5, new tiger.math.Rgba(1, 1, 2, 1)));
    }
}
