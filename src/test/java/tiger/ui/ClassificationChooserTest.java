package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.math.Rgba;
import tiger.render.Classification;
import tiger.render.CompositingMode;
import tiger.render.IsoSurface;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;

/**
 * The chooser's rule is the renderer's: over every scheme, TF kind (1D, 2D, none), shading and jitter the viewer can
 * set, {@link ClassificationChooser#whyNot} gives no reason exactly where {@link RenderSettings} accepts
 * pre-integration, so a disabled chooser never hides a setting that renders and an enabled one never leads to a
 * refused frame.
 */
class ClassificationChooserTest {
    @Test
    void enabledExactlyWhereTheRendererAcceptsPreIntegration() {
        TransferFunctionImage tf1D = TransferFunctionPresets.middleBand().bake(TransferFunction.DEFAULT_RESOLUTION);
        TransferFunctionImage tf2D =
                TransferFunctionPresets.gradientBoundaries().bake(TransferFunction.DEFAULT_RESOLUTION);
        List<String> mismatches = new ArrayList<>();
        int accepted = 0, settings = 0;
        for (CompositingMode m : CompositingMode.values()) {
            for (String kind : List.of("1D", "2D", "no")) {
                for (boolean shaded : new boolean[] {false, true}) {
                    for (boolean jitter : new boolean[] {false, true}) {
                        RenderSettings s;
                        try {
                            RenderSettings.Builder b = RenderSettings.builder(8, 8);
                            if (kind.equals("1D")) b.transferFunction1D(tf1D);
                            if (kind.equals("2D")) b.transferFunction2D(tf2D);
                            s = settings(b, m, shaded, jitter);
                        } catch (IllegalArgumentException notAViewerSetting) {
                            continue; // e.g. a composite without a TF: the viewer never asks for it
                        }
                        settings++;
                        boolean accepts = accepts(s);
                        if (accepts) accepted++;
                        String why = ClassificationChooser.whyNot(s);
                        if ((why == null) != accepts)
                            mismatches.add(m + ", " + kind + " TF, shaded " + shaded + " jitter " + jitter
                                    + ": renderer accepts " + accepts + ", chooser says " + why);
                    }
                }
            }
        }
        assertEquals(List.of(), mismatches);
        // ftb and btf with the 1D TF, unshaded, unjittered: the only two, of all these settings
        assertEquals(2, accepted, "of " + settings);
    }

    private static RenderSettings settings(
            RenderSettings.Builder b, CompositingMode m, boolean shaded, boolean jitter) {
        return b.mode(m)
                .shading(shaded ? Shading.DEFAULT : null)
                .jitter(jitter)
                .isoSurfaces(List.of(new IsoSurface(0.5, new Rgba(1, 1, 1, 1))))
                .build();
    }

    private static boolean accepts(RenderSettings s) {
        try {
            s.toBuilder().classification(Classification.PREINTEGRATED).build();
            return true;
        } catch (IllegalArgumentException refused) {
            return false;
        }
    }
}
