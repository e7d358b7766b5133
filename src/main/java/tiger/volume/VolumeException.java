package tiger.volume;

import java.nio.file.Path;

/**
 * The one exception a volume read throws for bad input. Its message names the file and what is wrong
 * with it, so that a user can act on it without a stack trace. Unchecked, like every exception of the library.
 */
public class VolumeException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /** The problem {@code problem} with {@code file}. */
    public VolumeException(Path file, String problem) {
        super(file + ": " + problem);
    }

    /** The problem {@code problem} with {@code file}, found through {@code cause}. */
    public VolumeException(Path file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
    }
}
