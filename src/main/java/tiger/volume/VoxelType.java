package tiger.volume;

/** The stored type of one voxel. Multi-byte types are held little-endian in a {@link Volume}'s buffer. */
public enum VoxelType {
    UINT8(1, false, true),
    INT8(1, true, true),
    UINT16(2, false, true),
    INT16(2, true, true),
    INT32(4, true, true),
    UINT32(4, false, true),
    FLOAT32(4, true, false),
    FLOAT64(8, true, false);

    private final int bytes;
    private final boolean signed;
    private final boolean integer;

    VoxelType(int bytes, boolean signed, boolean integer) {
        this.bytes = bytes;
        this.signed = signed;
        this.integer = integer;
    }

    public int bytes() { return bytes; }

    public boolean isSigned() { return signed; }

    public boolean isInteger() { return integer; }

    /** Parses the command-line and sidecar spelling ({@code uint8}, {@code int16}, {@code float32}, ...). */
    public static VoxelType parse(String name) {
        for (VoxelType t : values()) {
            if (t.name().equalsIgnoreCase(name)) return t;
        }
        throw new IllegalArgumentException("unknown voxel type '" + name + "' (expected uint8, int8, uint16, int16,"
                + " int32, uint32, float32 or float64)");
    }

    /** Whether a float (the renderer's precision) holds every value of the type: not so for 32-bit integers and float64. */
    public boolean fitsFloat() { return bytes <= 2 || this == FLOAT32; }

    public String label() { return name().toLowerCase(java.util.Locale.ROOT); }
}
