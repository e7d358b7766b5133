package tiger.volume;

/** The stored type of one voxel. Multi-byte types are held little-endian in a {@link Volume}'s buffer. */
public enum VoxelType {
    UINT8(1, false, true),
    INT8(1, true, true),
    UINT16(2, false, true),
    INT16(2, true, true),
    FLOAT32(4, true, false);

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
        throw new IllegalArgumentException("unknown voxel type '" + name + "' (expected uint8, int8, uint16, int16 or float32)");
    }

    public String label() { return name().toLowerCase(java.util.Locale.ROOT); }
}
