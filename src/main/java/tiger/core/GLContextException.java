package tiger.core;

/**
 * A GL context that could not be created or used: no route to a context, work on its GL thread that failed with a
 * checked exception (the cause), or a caller interrupted while it waited for that work.
 */
public final class GLContextException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /**
     * An exception with {@code message} and the {@code cause} it wraps, if any.
     * @param message what failed
     * @param cause the exception behind it, or null
     */
    public GLContextException(String message, Throwable cause) {
        super(message, cause);
    }
}
