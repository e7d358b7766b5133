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
    /** Signed 32-bit integers; a float holds them exactly up to 2^24. */
    INT32(4, true, true),
    /** Unsigned 32-bit integers; a float holds them exactly up to 2^24. */
    UINT32(4, false, true),
    /** 32-bit IEEE floats. */
    FLOAT32(4, true, false),
    /** 64-bit IEEE floats, which the renderer keeps as 32-bit floats. */
    FLOAT64(8, true, false);

    private final int bytes;
    private final boolean signed;
    private final boolean integer;

    VoxelType(int bytes, boolean signed, boolean integer) {
        this.bytes = bytes;
        this.signed = signed;
        this.integer = integer;
    }

    /** {@return the bytes one voxel takes} */
    public int bytes() {
        return bytes;
    }

    /** {@return whether the type holds negative values} */
    public boolean isSigned() {
        return signed;
    }

    /** {@return whether the type is an integer type} */
    public boolean isInteger() {
        return integer;
    }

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
        throw new IllegalArgumentException("unknown voxel type '" + name + "' (expected uint8, int8, uint16, int16,"
                + " int32, uint32, float32 or float64)");
    }

    /** {@return whether a float, the renderer's precision, holds every value of the type: not so for 32-bit integers and float64} */
    public boolean fitsFloat() {
        return bytes <= 2 || this == FLOAT32;
    }

    /**
     * {@return the stored value of the voxel of this type at byte {@code at} of the little-endian {@code data}}
     * @param data the voxels; its byte order is the caller's to set little-endian
     * @param at the voxel's first byte
     */
    public double stored(java.nio.ByteBuffer data, int at) {
        switch (this) {
            case UINT8:
                return data.get(at) & 0xFF;
            case INT8:
                return data.get(at);
            case UINT16:
                return data.getShort(at) & 0xFFFF;
            case INT16:
                return data.getShort(at);
            case INT32:
                return data.getInt(at);
            case UINT32:
                return data.getInt(at) & 0xFFFFFFFFL;
            case FLOAT32:
                return data.getFloat(at);
            case FLOAT64:
                return data.getDouble(at);
            default:
                throw new AssertionError(this);
        }
    }

    /** {@return the command-line and sidecar spelling, e.g. {@code uint16}} */
    public String label() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }
}
