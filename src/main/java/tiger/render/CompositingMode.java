package tiger.render;

import java.util.Locale;

/** How samples along a ray combine into a pixel (RENDER_CONTRACT section 5), with its command-line name. */
public enum CompositingMode {
    /** Emission–absorption from the eye outwards, with early ray termination. */
    FRONT_TO_BACK("ftb"),
    /** Emission–absorption from the exit point towards the eye; equals front-to-back without early termination. */
    BACK_TO_FRONT("btf"),
    /** Maximum intensity projection: the largest normalized value along the ray. */
    MIP("mip"),
    /** Average intensity projection: the mean normalized value over the ray's samples. */
    AIP("aip"),
    /** Minimum intensity projection: the smallest normalized value along the ray. */
    MINIP("minip");

    private final String cliName;

    CompositingMode(String cliName) { this.cliName = cliName; }

    /** The spelling of {@code --mode}: ftb, btf, mip, aip or minip. */
    public String cliName() { return cliName; }

    /** Whether the mode reduces the ray to one value {@code m} (shown grey, or through a 1D TF) instead of compositing. */
    public boolean isProjection() { return this == MIP || this == AIP || this == MINIP; }

    /** Parses a {@link #cliName()}, ignoring case. */
    public static CompositingMode parse(String name) {
        for (CompositingMode mode : values()) {
            if (mode.cliName.equals(name.toLowerCase(Locale.ROOT))) return mode;
        }
        throw new IllegalArgumentException("unknown compositing mode '" + name
                + "' (expected ftb, btf, mip, aip or minip)");
    }
}
