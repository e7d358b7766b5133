package tiger.volume.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Pattern;
import tiger.volume.VolumeException;

/**
 * A printf-style file name with one integer conversion, as slice series and detached headers name their files:
 * {@code CThead.%d}, {@code %03d.raw.gz}, {@code slice%4d.png} ({@code %%} is a literal percent sign).
 */
final class SlicePattern {
    /** Most files a pattern may expand to: far more than any series, few enough to list. */
    static final int MAX_FILES = 1 << 20;

    private static final Pattern ONE_INTEGER = Pattern.compile("(?:[^%]|%%)*%0?\\d{0,3}d(?:[^%]|%%)*");

    private final Path folder;
    private final String name;

    private SlicePattern(Path folder, String name) {
        this.folder = folder;
        this.name = name;
    }

    /** Whether {@code name} holds exactly one integer conversion and no other. */
    static boolean isPattern(String name) {
        return ONE_INTEGER.matcher(name).matches();
    }

    /**
     * @param pattern a path whose last name is a pattern, relative names resolved against {@code folder}
     * @param file    the file messages name (the pattern itself, or the header that holds it)
     */
    static SlicePattern parse(Path file, Path folder, String pattern) throws VolumeException {
        Path path = folder.resolve(pattern);
        String name = path.getFileName() == null ? "" : path.getFileName().toString();
        if (!isPattern(name)) {
            throw new VolumeException(
                    file,
                    "'" + pattern + "' is not a file name pattern with one integer conversion such as %d or %03d");
        }
        return new SlicePattern(path.getParent() == null ? Path.of("") : path.getParent(), name);
    }

    Path file(int index) {
        return folder.resolve(String.format(Locale.ROOT, name, index));
    }

    /** The files for {@code first}, {@code first + step}, ... up to and including {@code last}. */
    List<Path> files(Path file, long first, long last, long step) throws VolumeException {
        String range = "pattern range " + first + " to " + last + " by " + step;
        if (Math.max(Math.abs(first), Math.abs(last)) > Integer.MAX_VALUE || Math.abs(step) > Integer.MAX_VALUE) {
            throw new VolumeException(file, range + " goes beyond 32-bit indices");
        }
        if (step == 0 || (last - first) / step < 0) throw new VolumeException(file, range + " is empty");
        long count = (last - first) / step + 1;
        if (count > MAX_FILES) throw new VolumeException(file, range + " names more than " + MAX_FILES + " files");
        List<Path> files = new ArrayList<>((int) count);
        for (long n = 0; n < count; n++) files.add(file((int) (first + n * step)));
        return files;
    }
}
