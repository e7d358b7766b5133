package tiger.volume.io;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import tiger.volume.VolumeException;

/**
 * A header's named fields as text, with typed getters whose errors name the file and the field. Field names are
 * case-insensitive; a repeated field keeps its last value.
 */
final class HeaderFields {
    private final Path file;
    private final Map<String, String> values = new HashMap<>();

    HeaderFields(Path file) {
        this.file = file;
    }

    void put(String name, String value) {
        values.put(key(name), value.trim());
    }

    Optional<String> text(String name) {
        return Optional.ofNullable(values.get(key(name)));
    }

    String required(String name) throws VolumeException {
        String value = values.get(key(name));
        if (value == null) throw error("has no '" + name + "' field");
        return value;
    }

    /** Exactly {@code count} whole numbers, separated by white space. */
    long[] longs(String name, int count) throws VolumeException {
        String[] words = words(name, count);
        long[] numbers = new long[count];
        for (int n = 0; n < count; n++) {
            try {
                numbers[n] = Long.parseLong(words[n]);
            } catch (NumberFormatException e) {
                throw error("field '" + name + "' holds '" + words[n] + "', not a whole number");
            }
        }
        return numbers;
    }

    /** Exactly {@code count} numbers, separated by white space; {@code nan} in any case is NaN. */
    double[] doubles(String name, int count) throws VolumeException {
        String[] words = words(name, count);
        double[] numbers = new double[count];
        for (int n = 0; n < count; n++) numbers[n] = number(name, words[n]);
        return numbers;
    }

    /** Parses one number of field {@code name}; {@code nan} in any case is NaN. */
    double number(String name, String word) throws VolumeException {
        if (word.equalsIgnoreCase("nan")) return Double.NaN;
        try {
            return Double.parseDouble(word);
        } catch (NumberFormatException e) {
            throw error("field '" + name + "' holds '" + word + "', not a number");
        }
    }

    VolumeException error(String problem) {
        return new VolumeException(file, problem);
    }

    private String[] words(String name, int count) throws VolumeException {
        String[] words = required(name).split("\\s+");
        if (words.length != count || words[0].isEmpty()) {
            throw error("field '" + name + "' should hold " + count + " values, got '" + values.get(key(name)) + "'");
        }
        return words;
    }

    private static String key(String name) {
        return name.toLowerCase(Locale.ROOT);
    }
}
