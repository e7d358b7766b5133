package tiger.render;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Which ray-casting shader a scene needs: the one ray loop with the scheme's compositing functions, and the
 * {@code #define}s that switch on only the code the scene uses (no gradient code without a 2D TF or shading, no
 * jitter code with jitter off, no early termination test when it is disabled, no skipping code on dense scenes where
 * it does not pay, no clip-plane code without clip planes, no geometry code without {@link OpaqueGeometry}, the 1D TF
 * as arithmetic when a few linear pieces make it, no statistics target unless someone reads it, the box frame's map
 * to the world only for a volume that an affine places).
 * Equal variants share one compiled program.
 *
 * @param tfPieces the composite's 1D TF as this many linear pieces ({@link #PIECE_COUNTS}), or 0 for its texture
 * @param oriented whether the volume's box is placed by its affine ({@link VolumeBox#oriented()})
 * @param bricked whether the volume is sampled through bricks ({@link SampledVolume#bricked()})
 * @param preIntegrated whether the composite reads its pieces from a {@link PreIntegrationTable} (no TF lookup)
 */
record RaycastVariant(
        CompositingMode mode,
        boolean tf1D,
        boolean tf2D,
        int tfPieces,
        boolean precomputedGradient,
        boolean jitter,
        boolean earlyTermination,
        boolean emptySpaceSkipping,
        boolean projectionEarlyExit,
        boolean shading,
        boolean clipPlanes,
        boolean geometry,
        boolean statistics,
        boolean oriented,
        boolean bricked,
        boolean preIntegrated) {
    /**
     * The piece counts a shader is compiled for; a TF with fewer pieces pads to the next, so that dragging or
     * adding a control point rarely compiles a new variant. Beyond the last the texture fetch is cheaper. On
     * llvmpipe a piece costs about a thirteenth of the fetch on a dense scene (engine, 512²: 8 pieces 91 ms, the
     * fetch 102 ms, 16 pieces 111 ms); with empty-space skipping, the arithmetic runs in the leaping iterations
     * too, while llvmpipe leaves out a fetch no lane needs, and more than 4 pieces lost to the fetch (engine,
     * narrow band: 8 pieces 35 ms, the fetch 30 ms).
     */
    static final int[] PIECE_COUNTS = {2, 4, 8};
    /** The most pieces a variant with empty-space skipping evaluates. */
    static final int MAX_PIECES_WHEN_SKIPPING = 4;

    /**
     * The variant for {@code s}; {@code skipEmptySpace} says whether skipping pays for this scene's occupancy (for MIP
     * and MinIP: whether to leap over blocks that cannot change the ray's value), {@code tfPieces} how many linear
     * pieces make the 1D TF (0: too many, or unknown), and {@code oriented} whether an affine places the box.
     */
    static RaycastVariant of(RenderSettings s, boolean skipEmptySpace, int tfPieces, boolean oriented) {
        boolean tf2D = s.transferFunction2D() != null;
        boolean composite = !s.mode().isProjection();
        int padded = 0;
        int most = composite && skipEmptySpace ? MAX_PIECES_WHEN_SKIPPING : maxPieces();
        if (composite && !s.isPreIntegrated() && tfPieces > 0 && tfPieces <= most) {
            for (int count : PIECE_COUNTS) {
                if (tfPieces <= count) {
                    padded = count;
                    break;
                }
            }
        }
        return new RaycastVariant(
                s.mode(),
                s.transferFunction1D() != null,
                tf2D,
                padded,
                s.needsGradient() && s.gradientSource() == GradientSource.PRECOMPUTED,
                s.jitter(),
                composite && s.earlyTermination(),
                (composite || s.mode().isExtremeProjection()) && skipEmptySpace,
                s.mode().isProjection() && s.projectionEarlyExit(),
                s.isShaded(),
                !s.clipping().planes().isEmpty(),
                false,
                false,
                oriented,
                false,
                s.isPreIntegrated());
    }

    /**
     * This variant with what the renderer decides rather than the settings: whether it reads opaque geometry's depth
     * and colour, whether it writes each ray's sample and leap counts into the statistics target, and whether it
     * samples bricks.
     */
    RaycastVariant withRendererInputs(boolean geometry, boolean statistics, boolean bricked) {
        return new RaycastVariant(
                mode,
                tf1D,
                tf2D,
                tfPieces,
                precomputedGradient,
                jitter,
                earlyTermination,
                emptySpaceSkipping,
                projectionEarlyExit,
                shading,
                clipPlanes,
                geometry,
                statistics,
                oriented,
                bricked,
                preIntegrated);
    }

    /** The most pieces any variant evaluates. */
    static int maxPieces() {
        return PIECE_COUNTS[PIECE_COUNTS.length - 1];
    }

    /** The one ray-casting shader; the scheme's compositing functions come in through {@code COMPOSITING}. */
    String fragmentShader() {
        return "raycast/raycast.frag";
    }

    Map<String, String> defines() {
        Map<String, String> d = new LinkedHashMap<>();
        d.put("COMPOSITING", '"' + mode.compositingShader() + '"');
        if (tf1D) d.put("TF_1D", "1");
        if (tf2D) d.put("TF_2D", "1");
        if (tfPieces > 0) d.put("TF_PIECES", Integer.toString(tfPieces));
        if (precomputedGradient) d.put("GRADIENT_PRECOMPUTED", "1");
        if (jitter) d.put("JITTER", "1");
        if (earlyTermination) d.put("EARLY_TERMINATION", "1");
        if (emptySpaceSkipping) d.put("EMPTY_SPACE_SKIPPING", "1");
        if (emptySpaceSkipping && mode.isExtremeProjection()) d.put("PROJECTION_LEAPS", "1");
        if (projectionEarlyExit) d.put("PROJECTION_EARLY_EXIT", "1");
        if (shading) d.put("SHADING", "1");
        if (clipPlanes) d.put("CLIP_PLANES", Integer.toString(Clipping.MAX_PLANES));
        if (geometry) d.put("GEOMETRY", "1");
        if (statistics) d.put("RAY_STATISTICS", "1");
        if (oriented) d.put("ORIENTED", "1");
        if (bricked) d.put("BRICKED", "1");
        if (preIntegrated) d.put("PREINTEGRATED", "1");
        return d;
    }
}
