package tiger.volume.io;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Writes small MINC 1 files (NetCDF CDF-1, or CDF-2) for tests: the image's dimensions slowest first, spatial dimension
 * variables with step, start and direction cosines, {@code image-max}/{@code image-min} over the image's first
 * dimensions, and the image's stored bytes, big-endian, as the caller gives them.
 */
final class MincWriter {
    /** NetCDF type codes. */
    static final int BYTE = 1, CHAR = 2, SHORT = 3, INT = 4, FLOAT = 5, DOUBLE = 6;

    private record Variable(String name, List<Integer> dims, Map<String, Object> attributes, int type, byte[] data) {}

    private final Map<String, Integer> dimensions = new LinkedHashMap<>();
    private final List<Variable> variables = new ArrayList<>();
    private boolean offsets64;

    /** Writes CDF-2, whose begin offsets are 64-bit, instead of CDF-1. */
    MincWriter offsets64() {
        offsets64 = true;
        return this;
    }

    /** Adds a dimension; the image's are given slowest first. */
    MincWriter dimension(String name, int length) {
        dimensions.put(name, length);
        return this;
    }

    /** A spatial dimension's variable: step, start and direction cosines (null leaves an attribute out). */
    MincWriter axis(String name, Double step, Double start, double[] cosines) {
        Map<String, Object> attributes = new LinkedHashMap<>();
        attributes.put("spacing", "regular__");
        if (step != null) attributes.put("step", new double[] {step});
        if (start != null) attributes.put("start", new double[] {start});
        if (cosines != null) attributes.put("direction_cosines", cosines);
        variables.add(new Variable(name, List.of(), attributes, INT, new byte[0]));
        return this;
    }

    /** {@code image-max} or {@code image-min} over the first {@code dims} of the image's dimensions, as doubles. */
    MincWriter scale(String name, List<String> dims, double... values) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        DataOutputStream out = new DataOutputStream(bytes);
        for (double v : values) out.writeDouble(v);
        variables.add(new Variable(name, ids(dims), Map.of(), DOUBLE, bytes.toByteArray()));
        return this;
    }

    /** The image variable: its dimensions, type code, attributes (text or double[]) and stored big-endian bytes. */
    MincWriter image(List<String> dims, int type, Map<String, Object> attributes, byte[] data) {
        variables.add(new Variable("image", ids(dims), attributes, type, data));
        return this;
    }

    void write(Path file) throws IOException {
        int headerBytes = header(0).length;
        Files.write(file, FormatWriters.concat(header(headerBytes), data()));
    }

    private byte[] data() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (Variable v : variables) out.writeBytes(padded(v.data()));
        return out.toByteArray();
    }

    private byte[] header(int dataStart) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        DataOutputStream out = new DataOutputStream(bytes);
        out.write(new byte[] {'C', 'D', 'F', (byte) (offsets64 ? 2 : 1)});
        out.writeInt(0);
        out.writeInt(10);
        out.writeInt(dimensions.size());
        for (Map.Entry<String, Integer> d : dimensions.entrySet()) {
            name(out, d.getKey());
            out.writeInt(d.getValue());
        }
        out.writeLong(0); // no global attributes
        out.writeInt(11);
        out.writeInt(variables.size());
        long begin = dataStart;
        for (Variable v : variables) {
            name(out, v.name());
            out.writeInt(v.dims().size());
            for (int d : v.dims()) out.writeInt(d);
            attributes(out, v.attributes());
            out.writeInt(v.type());
            out.writeInt(padded(v.data()).length);
            if (offsets64) out.writeLong(begin);
            else out.writeInt((int) begin);
            begin += padded(v.data()).length;
        }
        return bytes.toByteArray();
    }

    private static void attributes(DataOutputStream out, Map<String, Object> attributes) throws IOException {
        if (attributes.isEmpty()) {
            out.writeLong(0);
            return;
        }
        out.writeInt(12);
        out.writeInt(attributes.size());
        for (Map.Entry<String, Object> a : attributes.entrySet()) {
            name(out, a.getKey());
            if (a.getValue() instanceof String text) {
                out.writeInt(CHAR);
                byte[] chars = text.getBytes(StandardCharsets.ISO_8859_1);
                out.writeInt(chars.length);
                out.write(padded(chars));
            } else {
                double[] numbers = (double[]) a.getValue();
                out.writeInt(DOUBLE);
                out.writeInt(numbers.length);
                for (double n : numbers) out.writeDouble(n);
            }
        }
    }

    private static void name(DataOutputStream out, String name) throws IOException {
        byte[] chars = name.getBytes(StandardCharsets.UTF_8);
        out.writeInt(chars.length);
        out.write(padded(chars));
    }

    private List<Integer> ids(List<String> dims) {
        List<String> names = new ArrayList<>(dimensions.keySet());
        return dims.stream().map(names::indexOf).toList();
    }

    private static byte[] padded(byte[] bytes) {
        return java.util.Arrays.copyOf(bytes, (bytes.length + 3) / 4 * 4);
    }
}
