package tiger.render;

import java.util.Locale;

/**
 * Where a 2D transfer function's gradient comes from on the GPU, with its command-line name. The contract's
 * definition (docs/rendering.md section 2) is the shader's central difference; a precomputed gradient texture
 * ({@link tiger.volume.GradientVolume}) filters to it up to 16-bit quantization, with one texture read per sample
 * instead of six; the CPU reference always evaluates the definition.
 */
public enum GradientSource {
    /** Central differences of the reconstructed value one voxel away per axis, in the fragment shader. */
    SHADER("shader"),
    /** A gradient texture computed once on the CPU (8 bytes a voxel). */
    PRECOMPUTED("precomputed");

    private final String cliName;

    GradientSource(String cliName) {
        this.cliName = cliName;
    }

    /** {@return the spelling of {@code --gradient}: shader or precomputed} */
    public String cliName() {
        return cliName;
    }

    /**
     * Parses a {@link #cliName()}, ignoring case.
     * @param name the spelling of {@code --gradient}
     * @return the source
     * @throws IllegalArgumentException when {@code name} is neither
     */
    public static GradientSource parse(String name) {
        for (GradientSource source : values()) {
            if (source.cliName.equals(name.toLowerCase(Locale.ROOT))) return source;
        }
        throw new IllegalArgumentException("unknown gradient source '" + name + "' (expected shader or precomputed)");
    }
}
