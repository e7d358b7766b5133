package tiger.cli;

/** A command line that cannot be understood; printed with the command's usage. */
final class UsageException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    UsageException(String message) {
        super(message);
    }
}
