package tiger.core;

/** A shader that could not be found, compiled or linked; the message names the file, the line and the driver's log. */
public final class ShaderException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /**
     * An exception with {@code message}.
     * @param message the file, line and driver log
     */
    public ShaderException(String message) {
        super(message);
    }
}
