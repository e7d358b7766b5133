package tiger.render;

/** The axis a slice is taken across. */
public enum SliceAxis {
    /** Across x: a slice of constant voxel index i. */
    X,
    /** Across y: a slice of constant voxel index j. */
    Y,
    /** Across z: a slice of constant voxel index k. */
    Z;

    /**
     * Parses x, y or z, ignoring case.
     * @param s the name
     * @return the axis
     * @throws IllegalArgumentException when {@code s} is none of them
     */
    public static SliceAxis parse(String s) {
        for (SliceAxis a : values()) if (a.name().equalsIgnoreCase(s)) return a;
        throw new IllegalArgumentException("axis must be x, y or z, got '" + s + "'");
    }
}
