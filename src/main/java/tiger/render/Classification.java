package tiger.render;

import java.util.Locale;

/**
 * How the composite schemes turn the volume along a ray into colour and opacity, with its command-line name. Both are
 * approximations of the contract's continuous model (docs/rendering.md section 4), judged by their error against it
 * (section 6); the GPU renderer and the CPU reference apply the same one.
 */
public enum Classification {
    /**
     * The midpoint rule: one sample in the middle of each of the ray's {@code n} pieces, classified by the TF and its
     * opacity corrected for the piece's length (the contract's default).
     */
    MIDPOINT("midpoint"),
    /**
     * Pre-integration (Engel, Kraus and Ertl 2001): each piece's colour and opacity integrated exactly (up to the
     * table's resolution) for the value running linearly between the samples at the piece's two ends
     * ({@link PreIntegrationTable}). Front-to-back and back-to-front with a 1D TF, without shading or jitter.
     */
    PREINTEGRATED("preintegrated");

    private final String cliName;

    Classification(String cliName) {
        this.cliName = cliName;
    }

    /** {@return the spelling of {@code --classification}: midpoint or preintegrated} */
    public String cliName() {
        return cliName;
    }

    /**
     * Parses a {@link #cliName()}, ignoring case.
     * @param name the spelling of {@code --classification}
     * @return the classification
     * @throws IllegalArgumentException when {@code name} is neither
     */
    public static Classification parse(String name) {
        for (Classification c : values()) {
            if (c.cliName.equals(name.toLowerCase(Locale.ROOT))) return c;
        }
        throw new IllegalArgumentException(
                "unknown classification '" + name + "' (expected midpoint or preintegrated)");
    }
}
