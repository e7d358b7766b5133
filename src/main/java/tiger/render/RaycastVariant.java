package tiger.render;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Which ray-casting shader a scene needs: the scheme's fragment shader and the {@code #define}s that switch on
 * only the code the scene uses (no gradient code without a 2D TF, no jitter code with jitter off, no early
 * termination test when it is disabled). Equal variants share one compiled program.
 */
record RaycastVariant(CompositingMode mode, boolean tf1D, boolean tf2D, boolean precomputedGradient, boolean jitter,
                      boolean earlyTermination) {

    static RaycastVariant of(RenderSettings s) {
        boolean tf2D = s.transferFunction2D() != null;
        return new RaycastVariant(s.mode(), s.transferFunction1D() != null, tf2D,
                tf2D && s.gradientSource() == GradientSource.PRECOMPUTED, s.jitter(),
                s.mode() == CompositingMode.FRONT_TO_BACK && s.earlyTermination());
    }

    String fragmentShader() {
        switch (mode) {
            case FRONT_TO_BACK: return "raycast/ftb.frag";
            case BACK_TO_FRONT: return "raycast/btf.frag";
            case MIP: return "raycast/mip.frag";
            case AIP: return "raycast/aip.frag";
            default: return "raycast/minip.frag";
        }
    }

    Map<String, String> defines() {
        Map<String, String> d = new LinkedHashMap<>();
        if (tf1D) d.put("TF_1D", "1");
        if (tf2D) d.put("TF_2D", "1");
        if (precomputedGradient) d.put("GRADIENT_PRECOMPUTED", "1");
        if (jitter) d.put("JITTER", "1");
        if (earlyTermination) d.put("EARLY_TERMINATION", "1");
        return d;
    }
}
