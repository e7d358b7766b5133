package tiger.volume.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import tiger.volume.VolumeException;

/**
 * The attributes of an AFNI {@code .HEAD} file: blocks of {@code type = }, {@code name = }, {@code count = } lines
 * and then {@code count} numbers (integer and float attributes) or a string from {@code '} to {@code ~}. Getters
 * name the file and the attribute in their errors.
 */
final class AfniHeader {
    /** Far above any real header (they are kilobytes, history notes included), so a huge file is no header. */
    private static final long MAX_BYTES = 16 << 20;

    /** The three lines that open an attribute; spaces and tabs only between words, so no input backtracks long. */
    private static final Pattern ATTRIBUTE = Pattern.compile(
            "type[ \\t]*=[ \\t]*(\\S+)[ \\t]*\\R[ \\t]*name[ \\t]*=[ \\t]*(\\S+)[ \\t]*\\R[ \\t]*count[ \\t]*=[ \\t]*(\\d+)[ \\t]*\\R?");

    private final Path file;
    private final Map<String, double[]> numbers = new HashMap<>();
    private final Map<String, String> strings = new HashMap<>();

    private AfniHeader(Path file) {
        this.file = file;
    }

    static AfniHeader read(Path file) throws VolumeException {
        long size = VolumeFiles.size(file);
        if (size > MAX_BYTES) throw new VolumeException(file, "is " + size + " bytes, too long for an AFNI .HEAD file");
        String text;
        try {
            text = new String(Files.readAllBytes(file), StandardCharsets.ISO_8859_1);
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
        AfniHeader header = new AfniHeader(file);
        Matcher m = ATTRIBUTE.matcher(text);
        int found = 0;
        boolean more = m.find();
        while (more) {
            String type = m.group(1), name = m.group(2), count = m.group(3);
            int start = m.end();
            more = m.find();
            header.put(type, name, count, text.substring(start, more ? m.start() : text.length()));
            found++;
        }
        if (found == 0)
            throw new VolumeException(file, "holds no AFNI attributes (type = ..., name = ..., count = ...)");
        return header;
    }

    private void put(String type, String name, String countText, String body) throws VolumeException {
        if (type.equals("string-attribute")) {
            int from = body.indexOf('\''), to = body.indexOf('~', from + 1);
            strings.put(name, from < 0 ? "" : body.substring(from + 1, to < 0 ? body.length() : to));
            return;
        }
        if (!type.equals("integer-attribute") && !type.equals("float-attribute")) {
            throw new VolumeException(
                    file, "attribute " + name + " has type '" + type + "', not an AFNI attribute type");
        }
        String[] words = body.trim().split("\\s+");
        long count = countText.length() > 9 ? Long.MAX_VALUE : Long.parseLong(countText);
        if (words[0].isEmpty() || count > words.length) {
            throw new VolumeException(
                    file,
                    "attribute " + name + " has count " + countText + " but holds "
                            + (words[0].isEmpty() ? 0 : words.length) + " values");
        }
        double[] values = new double[(int) count];
        for (int n = 0; n < count; n++) {
            try {
                values[n] = Double.parseDouble(words[n]);
            } catch (NumberFormatException e) {
                throw new VolumeException(file, "attribute " + name + " holds '" + words[n] + "', not a number");
            }
        }
        numbers.put(name, values);
    }

    /** The attribute's string, or null when absent. */
    String string(String name) {
        return strings.get(name);
    }

    /** The attribute's numbers, or null when absent. */
    double[] numbers(String name) {
        return numbers.get(name);
    }

    /** At least {@code count} numbers of the attribute. */
    double[] required(String name, int count) throws VolumeException {
        double[] values = numbers.get(name);
        if (values == null) throw new VolumeException(file, "has no " + name + " attribute");
        if (values.length < count) {
            throw new VolumeException(
                    file, "attribute " + name + " holds " + values.length + " values, fewer than " + count);
        }
        return values;
    }

    /** The attribute's value {@code n} as a whole number. */
    long whole(String name, int n) throws VolumeException {
        double v = required(name, n + 1)[n];
        if (v != Math.rint(v) || Math.abs(v) > Integer.MAX_VALUE) {
            throw new VolumeException(file, "attribute " + name + " holds " + v + ", not a whole number");
        }
        return (long) v;
    }
}
