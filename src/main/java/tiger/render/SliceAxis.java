package tiger.render;

/** The axis a slice is taken across. */
public enum SliceAxis {
    X, Y, Z;

    public static SliceAxis parse(String s) {
        for (SliceAxis a : values()) if (a.name().equalsIgnoreCase(s)) return a;
        throw new IllegalArgumentException("axis must be x, y or z, got '" + s + "'");
    }
}
