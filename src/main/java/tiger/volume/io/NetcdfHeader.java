package tiger.volume.io;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import tiger.volume.VolumeException;

/**
 * The header of a NetCDF classic file (CDF-1, magic {@code CDF\1}; CDF-2, {@code CDF\2}, 64-bit offsets), the
 * container of MINC 1: dimensions, global attributes and variables with their attributes, types and begin offsets,
 * all big-endian. Bounded: every count and length is checked against the header bytes left and every variable's
 * data against the file's size before anything is allocated from it.
 */
final class NetcdfHeader {
    /** NetCDF's external types, by their codes 1 to 6. */
    enum Type {
        BYTE(1),
        CHAR(1),
        SHORT(2),
        INT(4),
        FLOAT(4),
        DOUBLE(8);

        final int bytes;

        Type(int bytes) {
            this.bytes = bytes;
        }
    }

    /** A dimension; a length of 0 marks the record (unlimited) dimension. */
    record Dimension(String name, long length) {}

    /** An attribute: text for {@link Type#CHAR}, numbers otherwise. */
    record Attribute(Type type, String text, double[] numbers) {}

    /** A variable: its dimensions (indices into {@link #dimensions()}), attributes, type and first byte. */
    record Variable(String name, int[] dimensions, Map<String, Attribute> attributes, Type type, long begin) {
        Optional<Attribute> attribute(String name) {
            return Optional.ofNullable(attributes.get(name));
        }
    }

    private static final int DIMENSION_TAG = 10, VARIABLE_TAG = 11, ATTRIBUTE_TAG = 12;

    private final List<Dimension> dimensions;
    private final Map<String, Variable> variables;

    private NetcdfHeader(List<Dimension> dimensions, Map<String, Variable> variables) {
        this.dimensions = dimensions;
        this.variables = variables;
    }

    /** Whether {@code head} starts with a NetCDF classic magic, {@code CDF} and version 1, 2 or 5. */
    static boolean hasMagic(byte[] head) {
        return head.length >= 4 && head[0] == 'C' && head[1] == 'D' && head[2] == 'F' && head[3] >= 1 && head[3] <= 5;
    }

    /**
     * @param bytes the file's first bytes, all of the header among them
     * @param fileSize the file's size, which bounds every variable's data
     * @throws VolumeException naming {@code file} if the header is broken, ends early, or is CDF-5
     */
    static NetcdfHeader parse(Path file, byte[] bytes, long fileSize) throws VolumeException {
        return new Parser(file, bytes, fileSize).header();
    }

    Optional<Variable> variable(String name) {
        return Optional.ofNullable(variables.get(name));
    }

    /** The lengths of {@code v}'s dimensions, slowest first. */
    long[] shape(Variable v) {
        long[] shape = new long[v.dimensions().length];
        for (int d = 0; d < shape.length; d++)
            shape[d] = dimensions.get(v.dimensions()[d]).length();
        return shape;
    }

    /** The names of {@code v}'s dimensions, slowest first. */
    List<String> dimensionNames(Variable v) {
        List<String> names = new ArrayList<>();
        for (int d : v.dimensions()) names.add(dimensions.get(d).name());
        return names;
    }

    /** The next value of {@code type} in {@code in}, big-endian as NetCDF stores it; not for {@link Type#CHAR}. */
    static double value(ByteBuffer in, Type type) {
        switch (type) {
            case BYTE:
                return in.get();
            case SHORT:
                return in.getShort();
            case INT:
                return in.getInt();
            case FLOAT:
                return in.getFloat();
            default:
                return in.getDouble();
        }
    }

    /** Reads the header field by field, each count checked against the bytes left before it is used. */
    private static final class Parser {
        private final Path file;
        private final ByteBuffer in;
        private final long fileSize;
        private boolean offsets64;

        Parser(Path file, byte[] bytes, long fileSize) {
            this.file = file;
            this.in = ByteBuffer.wrap(bytes).order(ByteOrder.BIG_ENDIAN);
            this.fileSize = fileSize;
        }

        NetcdfHeader header() throws VolumeException {
            need(8, "magic and record count");
            in.position(3);
            int version = in.get();
            if (version == 5) {
                throw error("is NetCDF CDF-5 (64-bit data), not the classic format MINC 1 uses (CDF-1 or CDF-2)");
            }
            if (version != 1 && version != 2)
                throw error("is no NetCDF classic file (magic CDF, version " + version + ")");
            offsets64 = version == 2;
            in.getInt(); // the record count: MINC images are fixed-size variables, records are not read
            List<Dimension> dimensions = dimensions();
            attributes("global attributes");
            Map<String, Variable> variables = variables(dimensions);
            return new NetcdfHeader(List.copyOf(dimensions), variables);
        }

        private List<Dimension> dimensions() throws VolumeException {
            int count = listCount(DIMENSION_TAG, "dimension list", 8);
            List<Dimension> dimensions = new ArrayList<>(count);
            for (int d = 0; d < count; d++) {
                String name = name("dimension " + d);
                need(4, "length of dimension " + name);
                long length = Integer.toUnsignedLong(in.getInt());
                if (length > fileSize) throw error("dimension " + name + " has length " + length + ", beyond the file");
                dimensions.add(new Dimension(name, length));
            }
            return dimensions;
        }

        private Map<String, Attribute> attributes(String of) throws VolumeException {
            int count = listCount(ATTRIBUTE_TAG, "list of " + of, 12);
            Map<String, Attribute> attributes = new LinkedHashMap<>();
            for (int a = 0; a < count; a++) {
                String name = name("attribute " + a + " of " + of);
                Type type = type("attribute " + name);
                int n = count("values of attribute " + name, type.bytes);
                if (type == Type.CHAR) {
                    String text = new String(in.array(), in.position(), n, StandardCharsets.ISO_8859_1);
                    in.position(in.position() + n);
                    attributes.put(name, new Attribute(type, text.replace("\0", ""), new double[0]));
                } else {
                    double[] numbers = new double[n];
                    for (int v = 0; v < n; v++) numbers[v] = value(in, type);
                    attributes.put(name, new Attribute(type, "", numbers));
                }
                pad(n * type.bytes);
            }
            return attributes;
        }

        private Map<String, Variable> variables(List<Dimension> dimensions) throws VolumeException {
            int count = listCount(VARIABLE_TAG, "variable list", 24);
            Map<String, Variable> variables = new LinkedHashMap<>();
            for (int v = 0; v < count; v++) {
                String name = name("variable " + v);
                int rank = count("dimensions of variable " + name, 4);
                int[] dims = new int[rank];
                for (int d = 0; d < rank; d++) {
                    dims[d] = in.getInt();
                    if (dims[d] < 0 || dims[d] >= dimensions.size()) {
                        throw error("variable " + name + " names dimension " + dims[d] + " of " + dimensions.size());
                    }
                }
                Map<String, Attribute> attributes = attributes("variable " + name);
                Type type = type("variable " + name);
                need(offsets64 ? 12 : 8, "size and begin of variable " + name);
                in.getInt(); // vsize: recomputed from the dimensions where the data are read
                long begin = offsets64 ? in.getLong() : Integer.toUnsignedLong(in.getInt());
                if (begin < 0 || begin > fileSize) {
                    throw error("variable " + name + " begins at byte " + begin + ", beyond the file's " + fileSize);
                }
                variables.put(name, new Variable(name, dims, Map.copyOf(attributes), type, begin));
            }
            return Map.copyOf(variables);
        }

        /** The count of a list that is either absent (two zero words) or tagged; each element at least {@code min} bytes. */
        private int listCount(int tag, String what, int min) throws VolumeException {
            need(8, what);
            int found = in.getInt();
            if (found == 0) {
                if (in.getInt() != 0) throw error("has a broken " + what + " (absent, yet a count follows)");
                return 0;
            }
            if (found != tag) throw error("has tag " + found + " where its " + what + " should start");
            return count(what, min);
        }

        /** A count of elements of at least {@code bytes} each, checked to fit the header bytes left. */
        private int count(String what, int bytes) throws VolumeException {
            need(4, "count of " + what);
            long n = Integer.toUnsignedLong(in.getInt());
            if (n * bytes > in.remaining()) {
                throw error("header says " + n + " " + what + ", more than its " + in.remaining()
                        + " bytes left can hold (truncated or broken header)");
            }
            return (int) n;
        }

        private String name(String what) throws VolumeException {
            int n = count("bytes in the name of " + what, 1);
            String name = new String(in.array(), in.position(), n, StandardCharsets.UTF_8);
            in.position(in.position() + n);
            pad(n);
            return name;
        }

        private Type type(String what) throws VolumeException {
            need(4, "type of " + what);
            int code = in.getInt();
            if (code < 1 || code > Type.values().length) {
                throw error(what + " has type " + code + ", not a NetCDF classic type (1 to 6)");
            }
            return Type.values()[code - 1];
        }

        /** Skips the padding of {@code n} bytes up to a multiple of four. */
        private void pad(long n) throws VolumeException {
            int padding = (int) ((4 - n % 4) % 4);
            need(padding, "padding");
            in.position(in.position() + padding);
        }

        private void need(int n, String what) throws VolumeException {
            if (in.remaining() < n) throw error("header ends early, in the " + what + " (truncated?)");
        }

        private VolumeException error(String problem) {
            return new VolumeException(file, problem);
        }
    }
}
