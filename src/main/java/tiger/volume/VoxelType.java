package tiger.volume;

/** The stored type of one voxel. Multi-byte types are held little-endian in a {@link Volume}'s buffer. */
public enum VoxelType {
    UINT8(1, true),
    INT8(1, true),
    UINT16(2, true),
    INT16(2, true),
    FLOAT32(4, false);

    private final int bytes;
    private final boolean integer;

    VoxelType(int bytes, boolean integer) {
        this.bytes = bytes;
        this.integer = integer;
    }

    public int bytes() { return bytes; }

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
