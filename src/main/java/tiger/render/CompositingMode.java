package tiger.render;

import java.util.Arrays;
import java.util.Locale;
import java.util.function.Function;
import java.util.stream.Collectors;

/**
 * How samples along a ray combine into a pixel (docs/rendering.md section 5), with its command-line name. Each scheme is
 * one GLSL file of compositing functions, {@code shaders/raycast/compositing/<cliName>.glsl}, and one {@link Compositor}
 * for the CPU reference; the ray walk around them is written once on each side.
 */
public enum CompositingMode {
    /** Emission–absorption from the eye outwards, with early ray termination. */
    FRONT_TO_BACK("ftb", "Front-to-back composite", false, FrontToBackCompositor::new),
    /** Emission–absorption from the exit point towards the eye; equals front-to-back without early termination. */
    BACK_TO_FRONT("btf", "Back-to-front composite", false, BackToFrontCompositor::new),
    /** Maximum intensity projection: the largest normalized value along the ray. */
    MIP("mip", "Maximum intensity", true, s -> new ExtremeProjectionCompositor(s, Math::max, Double.NEGATIVE_INFINITY)),
    /** Average intensity projection: the mean normalized value over the ray's samples. */
    AIP("aip", "Average intensity", true, AverageProjectionCompositor::new),
    /** Minimum intensity projection: the smallest normalized value along the ray. */
    MINIP(
            "minip",
            "Minimum intensity",
            true,
            s -> new ExtremeProjectionCompositor(s, Math::min, Double.POSITIVE_INFINITY)),
    /** Isosurfaces: where the value crosses each of up to four iso-values, front to back, with early termination. */
    ISO("iso", "Isosurfaces", false, IsoSurfaceCompositor::new);
    private final String cliName, label;
    private final boolean projection;
    private final Function<RenderSettings, Compositor> compositor;

    CompositingMode(String cliName, String label, boolean projection, Function<RenderSettings, Compositor> compositor) {
        this.cliName = cliName;
        this.label = label;
        this.projection = projection;
        this.compositor = compositor;
    }

    /** {@return the spelling of {@code --mode}: ftb, btf, mip, aip, minip or iso} */
    public String cliName() {
        return cliName;
    }

    /** {@return the scheme's name in the viewer} */
    public String label() {
        return label;
    }

    /** The shader piece of the scheme's compositing functions, under the shaders folder. */
    String compositingShader() {
        return "raycast/compositing/" + cliName + ".glsl";
    }

    /** A new compositor of one ray for the CPU reference. */
    Compositor compositor(RenderSettings settings) {
        return compositor.apply(settings);
    }

    /**
     * {@return whether the mode reduces the ray to one value {@code m} (shown grey, or through a 1D TF) instead of
     * compositing}
     */
    public boolean isProjection() {
        return projection;
    }

    /**
     * Whether the ray's value is the largest (MIP) or smallest (MinIP) of its samples, which a block whose value range
     * cannot pass the value so far leaves unchanged.
     */
    boolean isExtremeProjection() {
        return this == MIP || this == MINIP;
    }

    /**
     * Parses a {@link #cliName()}, ignoring case.
     * @param name the spelling of {@code --mode}
     * @return the mode
     * @throws IllegalArgumentException when {@code name} is none of them
     */
    public static CompositingMode parse(String name) {
        for (CompositingMode mode : values()) {
            if (mode.cliName.equals(name.toLowerCase(Locale.ROOT))) return mode;
        }
        throw new IllegalArgumentException("unknown compositing mode '" + name + "' (expected "
                + Arrays.stream(values()).map(CompositingMode::cliName).collect(Collectors.joining(", ")) + ")");
    }
}
