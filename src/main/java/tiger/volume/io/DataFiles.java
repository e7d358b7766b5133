package tiger.volume.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import tiger.volume.VolumeException;

/**
 * The data files a detached header (NRRD, MetaImage) names, in order: one file; a pattern with its first index,
 * last index and step ({@code quarter.%d 1 93 1}); or {@code LIST}, followed by one name per remaining header
 * line. Relative names are resolved against the header's folder; words after those the form needs (NRRD's
 * sub-dimension) are ignored, since every file holds an equal share either way.
 */
final class DataFiles {
    private DataFiles() {}

    static List<Path> parse(Path header, String field, AsciiHeader rest) throws VolumeException {
        Path folder = header.toAbsolutePath().getParent();
        String[] words = field.trim().split("\\s+");
        if (words[0].equals("LIST")) return listed(header, folder, rest);
        if (words.length >= 4 && SlicePattern.isPattern(words[0])) {
            long[] range = new long[3];
            for (int n = 0; n < 3; n++) {
                try {
                    range[n] = Long.parseLong(words[n + 1]);
                } catch (NumberFormatException e) {
                    throw new VolumeException(
                            header, "data file pattern '" + field + "' needs whole numbers for first, last and step");
                }
            }
            return SlicePattern.parse(header, folder, words[0]).files(header, range[0], range[1], range[2]);
        }
        return List.of(folder.resolve(field.trim()));
    }

    private static List<Path> listed(Path header, Path folder, AsciiHeader rest) throws VolumeException {
        List<Path> files = new ArrayList<>();
        for (String line; (line = rest.readLine()) != null; ) {
            if (line.isBlank()) continue;
            if (files.size() == SlicePattern.MAX_FILES) throw new VolumeException(header, "data file list is too long");
            files.add(folder.resolve(line.trim()));
        }
        if (files.isEmpty()) throw new VolumeException(header, "data file LIST names no files");
        return files;
    }
}
