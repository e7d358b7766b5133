package tiger.volume;

import java.nio.file.Path;

/**
 * The one exception a volume read throws for bad input. Its message names the file and what is wrong
 * with it, so that a user can act on it without a stack trace. Unchecked, like every exception of the library.
 */
public class VolumeException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /**
     * The problem {@code problem} with {@code file}.
     * @param file the file or folder at fault
     * @param problem what is wrong with it, for the user
     */
    public VolumeException(Path file, String problem) {
        super(file + ": " + problem);
    }

    /**
     * The problem {@code problem} with {@code file}, found through {@code cause}.
     * @param file the file or folder at fault
     * @param problem what is wrong with it, for the user
     * @param cause the exception that revealed it
     */
    public VolumeException(Path file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
    }

    /**
     * The problem {@code problem} with a source that is no local file, such as a key of a remote store.
     * @param source the source at fault: a URL, or a store and key
     * @param problem what is wrong with it, for the user
     * @param cause the exception that revealed it, or null
     */
    public VolumeException(String source, String problem, Throwable cause) {
        super(source + ": " + problem, cause);
    }
}
