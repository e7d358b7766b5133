package tiger.volume;

import java.nio.file.Path;

/**
 * The one exception a volume read throws for bad input. Its message names the file and what is wrong
 * with it, so that a user can act on it without a stack trace.
 */
public class VolumeException extends Exception {
    private static final long serialVersionUID = 1L;

    public VolumeException(Path file, String problem) {
        super(file + ": " + problem);
    }

    public VolumeException(Path file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
    }
}
