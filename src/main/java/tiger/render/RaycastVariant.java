package tiger.render;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Which ray-casting shader a scene needs: the scheme's fragment shader and the {@code #define}s that switch on
 * only the code the scene uses (no gradient code without a 2D TF or shading, no jitter code with jitter off, no early
 * termination test when it is disabled, no skipping code on dense scenes where it does not pay). Equal variants
 * share one compiled program.
 */
record RaycastVariant(CompositingMode mode, boolean tf1D, boolean tf2D, boolean precomputedGradient, boolean jitter,
                      boolean earlyTermination, boolean emptySpaceSkipping, boolean projectionEarlyExit,
                      boolean shading) {

    /** The variant for {@code s}; {@code skipEmptySpace} says whether skipping pays for this scene's occupancy. */
    static RaycastVariant of(RenderSettings s, boolean skipEmptySpace) {
        boolean tf2D = s.transferFunction2D() != null;
        boolean composite = !s.mode().isProjection();
        return new RaycastVariant(s.mode(), s.transferFunction1D() != null, tf2D,
                s.needsGradient() && s.gradientSource() == GradientSource.PRECOMPUTED, s.jitter(),
                s.mode() == CompositingMode.FRONT_TO_BACK && s.earlyTermination(),
                composite && skipEmptySpace,
                (s.mode() == CompositingMode.MIP || s.mode() == CompositingMode.MINIP) && s.projectionEarlyExit(),
                s.isShaded());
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
        if (emptySpaceSkipping) d.put("EMPTY_SPACE_SKIPPING", "1");
        if (projectionEarlyExit) d.put("PROJECTION_EARLY_EXIT", "1");
        if (shading) d.put("SHADING", "1");
        return d;
    }
}
