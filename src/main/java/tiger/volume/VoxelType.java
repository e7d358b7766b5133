package tiger.volume;

/** The stored type of one voxel. Multi-byte types are held little-endian in a {@link Volume}'s buffer. */
public enum VoxelType {
    /** Unsigned 8-bit integers. */
    UINT8(1, false, true),
    /** Signed 8-bit integers. */
    INT8(1, true, true),
    /** Unsigned 16-bit integers. */
    UINT16(2, false, true),
    /** Signed 16-bit integers. */
    INT16(2, true, true),
    /** 32-bit IEEE floats. */
    FLOAT32(4, true, false);

    private final int bytes;
    private final boolean signed;
    private final boolean integer;

    VoxelType(int bytes, boolean signed, boolean integer) {
        this.bytes = bytes;
        this.signed = signed;
        this.integer = integer;
    }

    /** {@return the bytes one voxel takes} */
    public int bytes() { return bytes; }

    /** {@return whether the type holds negative values} */
    public boolean isSigned() { return signed; }

    /** {@return whether the type is an integer type} */
    public boolean isInteger() { return integer; }

    /**
     * Parses the command-line and sidecar spelling ({@code uint8}, {@code int16}, {@code float32}, ...).
     * @param name the spelling, any case
     * @return the type
     * @throws IllegalArgumentException for an unknown name
     */
    public static VoxelType parse(String name) {
        for (VoxelType t : values()) {
            if (t.name().equalsIgnoreCase(name)) return t;
        }
        throw new IllegalArgumentException("unknown voxel type '" + name + "' (expected uint8, int8, uint16, int16 or float32)");
    }

    /** {@return the command-line and sidecar spelling, e.g. {@code uint16}} */
    public String label() { return name().toLowerCase(java.util.Locale.ROOT); }
}
