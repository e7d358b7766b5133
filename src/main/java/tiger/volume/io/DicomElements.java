package tiger.volume.io;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import tiger.volume.VolumeException;

/**
 * The attributes of one DICOM data set (or sequence item) that a volume needs: short values by tag, and the items
 * of the few sequences that hold such values (functional groups, LUTs), each item a data set of its own. Values
 * are kept as stored, in the data set's byte order, and read through typed accessors that name the file and the
 * tag when a value is malformed.
 */
final class DicomElements {
    private final Path file;
    private final ByteOrder order;
    private final Map<Integer, byte[]> values = new HashMap<>();
    private final Map<Integer, List<DicomElements>> sequences = new HashMap<>();

    DicomElements(Path file, ByteOrder order) {
        this.file = file;
        this.order = order;
    }

    void put(int tag, byte[] value) {
        values.put(tag, value);
    }

    void putSequence(int tag, List<DicomElements> items) {
        sequences.put(tag, items);
    }

    boolean has(int tag) {
        return values.containsKey(tag);
    }

    /** The items of sequence {@code tag}; empty when absent. */
    List<DicomElements> items(int tag) {
        return sequences.getOrDefault(tag, List.of());
    }

    /** The first item of sequence {@code tag}, or null. */
    DicomElements item(int tag) {
        List<DicomElements> items = items(tag);
        return items.isEmpty() ? null : items.get(0);
    }

    /** The value as text without its padding; empty when absent. */
    String text(int tag) {
        byte[] value = values.get(tag);
        return value == null
                ? ""
                : new String(value, StandardCharsets.ISO_8859_1)
                        .replace('\0', ' ')
                        .trim();
    }

    /** A US value, or {@code absent}. */
    int unsigned(int tag, int absent) {
        byte[] value = values.get(tag);
        return value == null || value.length < 2
                ? absent
                : ByteBuffer.wrap(value).order(order).getShort() & 0xFFFF;
    }

    /** The 16-bit words of a US, SS or OW value, unsigned; null when absent. */
    int[] words(int tag) {
        byte[] value = values.get(tag);
        if (value == null) return null;
        ByteBuffer b = ByteBuffer.wrap(value).order(order);
        int[] words = new int[value.length / 2];
        for (int n = 0; n < words.length; n++) words[n] = b.getShort() & 0xFFFF;
        return words;
    }

    /** The raw bytes of a value; null when absent. */
    byte[] bytes(int tag) {
        return values.get(tag);
    }

    /** A DS or IS value holding one number, or {@code absent}. */
    double number(int tag, double absent) throws VolumeException {
        double[] numbers = numbers(tag, 1);
        return numbers == null ? absent : numbers[0];
    }

    /** A DS or IS value of exactly {@code count} backslash-separated numbers; null when absent. */
    double[] numbers(int tag, int count) throws VolumeException {
        double[] numbers = numbers(tag);
        if (numbers != null && numbers.length != count) {
            throw new VolumeException(file, tagName(tag) + " holds '" + text(tag) + "', not " + count + " number(s)");
        }
        return numbers;
    }

    /** A DS or IS value of any number of backslash-separated numbers; null when absent. */
    double[] numbers(int tag) throws VolumeException {
        String text = text(tag);
        if (text.isEmpty()) return null;
        String[] words = text.split("\\\\");
        double[] numbers = new double[words.length];
        for (int n = 0; n < words.length; n++) {
            try {
                numbers[n] = Double.parseDouble(words[n].trim());
            } catch (NumberFormatException e) {
                throw new VolumeException(file, tagName(tag) + " holds '" + text + "', not numbers");
            }
        }
        return numbers;
    }

    static String tagName(int tag) {
        return String.format(Locale.ROOT, "(%04X,%04X)", tag >>> 16, tag & 0xFFFF);
    }
}
