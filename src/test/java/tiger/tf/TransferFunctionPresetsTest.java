package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import tiger.volume.ValueRange;

class TransferFunctionPresetsTest {
    private static final ValueRange CT = TransferFunctionPresets.CT_RANGE;

    @Test
    void theThesisTfsShowWhatTheirNamesSay() {
        TransferFunction1D ramp = TransferFunctionPresets.darkRampToWhite();
        assertEquals(0, ramp.evaluate(0).a());
        assertTrue(ramp.evaluate(0.3).r() < 0.2, "dark over the low values");
        assertEquals(1, ramp.evaluate(1).r());
        assertEquals(1, ramp.evaluate(1).a());

        TransferFunction1D high = TransferFunctionPresets.highBand();
        assertEquals(0, high.evaluate(0.5).a());
        assertTrue(high.evaluate(0.82).a() > 0.8);
        assertEquals(0, high.evaluate(0.95).a());

        TransferFunction1D middle = TransferFunctionPresets.middleBand();
        assertEquals(0, middle.evaluate(0.2).a());
        assertEquals(0.6, middle.evaluate(0.5).a(), 1e-12);
        assertEquals(0, middle.evaluate(0.8).a());

        TransferFunction2D boundaries = TransferFunctionPresets.gradientBoundaries();
        assertEquals(0, boundaries.evaluate(0.47, 0.9).a(), "between boundaries");
        assertTrue(
                boundaries.evaluate(0.38, 0.2).a()
                        < boundaries.evaluate(0.38, 0.9).a(),
                "rises with gradient");
    }

    @Test
    void ctPresetsSitAtTheirHounsfieldUnits() {
        TransferFunction1D bone = TransferFunctionPresets.ctBone(CT);
        assertEquals(0, bone.evaluate(CT.normalize(0)).a());
        assertTrue(bone.evaluate(CT.normalize(1000)).a() > 0.8);

        TransferFunction1D skin = TransferFunctionPresets.ctSkin(CT);
        assertEquals(0, skin.evaluate(CT.normalize(-1000)).a());
        assertTrue(skin.evaluate(CT.normalize(-200)).a() > 0.3);

        ValueRange narrow = new ValueRange(-200, 1800);
        TransferFunction1DTest.assertRgba(
                TransferFunctionPresets.ctBone(CT).evaluate(CT.normalize(500)),
                TransferFunctionPresets.ctBone(narrow).evaluate(narrow.normalize(500)));
    }

    @Test
    void everyPresetHasItsOwnName() {
        List<TransferFunctionPresets.Preset> all = TransferFunctionPresets.all(CT);
        assertEquals(
                all.size(),
                all.stream()
                        .map(TransferFunctionPresets.Preset::name)
                        .collect(Collectors.toSet())
                        .size());
        assertTrue(all.size() >= 6, "the thesis's four and CT bone and skin");
    }
}
