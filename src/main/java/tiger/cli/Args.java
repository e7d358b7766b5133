package tiger.cli;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * {@code --name value...} options and positional arguments. An option's values are the words up to the next
 * word starting with {@code --} (negative numbers count as values). An option is given once, except one that
 * the command reads with {@link #repeated}. Every option a command reads is marked used, and {@link #rejectUnused}
 * names any the command did not know.
 */
final class Args {
    private final Map<String, List<List<String>>> options = new LinkedHashMap<>(); // the values of each occurrence
    private final List<String> positional = new ArrayList<>();
    private final Set<String> used = new HashSet<>();
    private final List<String> words;

    Args(List<String> words) {
        this.words = List.copyOf(words);
        List<String> current = null;
        for (String w : words) {
            if (w.startsWith("--") && w.length() > 2) {
                current = new ArrayList<>();
                options.computeIfAbsent(w.substring(2), k -> new ArrayList<>()).add(current);
            } else if (current != null) {
                current.add(w);
            } else {
                positional.add(w);
            }
        }
    }

    boolean has(String name) {
        used.add(name);
        return options.containsKey(name);
    }

    /** The values of {@code --name}, exactly {@code min..max} of them, or null if absent. */
    List<String> values(String name, int min, int max) {
        if (!has(name)) return null;
        if (options.get(name).size() > 1) throw new UsageException("option --" + name + " given twice");
        return checked(name, options.get(name).get(0), min, max);
    }

    /** The values of each time {@code --name} is given, {@code count} each; empty if absent. */
    List<List<String>> repeated(String name, int count) {
        if (!has(name)) return List.of();
        List<List<String>> all = new ArrayList<>();
        for (List<String> v : options.get(name)) all.add(checked(name, v, count, count));
        return all;
    }

    private static List<String> checked(String name, List<String> v, int min, int max) {
        if (v.size() < min || v.size() > max) {
            String want = min == max ? String.valueOf(min) : min + " to " + max;
            throw new UsageException("--" + name + " takes " + want + " value(s), got " + v.size() + " " + v);
        }
        return v;
    }

    String string(String name, String fallback) {
        List<String> v = values(name, 1, 1);
        return v == null ? fallback : v.get(0);
    }

    String required(String name) {
        String v = string(name, null);
        if (v == null) throw new UsageException("--" + name + " is required");
        return v;
    }

    double number(String name, double fallback) {
        String v = string(name, null);
        return v == null ? fallback : parseDouble(name, v);
    }

    /** {@code --name MIB}, a positive number of MiB, in bytes; {@code fallback} bytes when absent. */
    long mebibytes(String name, long fallback) {
        double mib = number(name, fallback / 1048576.0);
        if (!(mib > 0) || Double.isInfinite(mib))
            throw new UsageException("--" + name + " must be a positive number of MiB");
        return (long) (mib * 1048576);
    }

    int integer(String name, int fallback) {
        String v = string(name, null);
        return v == null ? fallback : parseInt(name, v);
    }

    boolean flag(String name) {
        List<String> v = values(name, 0, 0);
        return v != null;
    }

    List<String> positional() {
        return positional;
    }

    /** The words as given, for a command that parses its own. */
    List<String> words() {
        used.addAll(options.keySet());
        return words;
    }

    static double parseDouble(String option, String v) {
        try {
            double d = Double.parseDouble(v);
            if (!Double.isFinite(d)) throw new NumberFormatException();
            return d;
        } catch (NumberFormatException e) {
            throw new UsageException("--" + option + ": '" + v + "' is not a finite number");
        }
    }

    static int parseInt(String option, String v) {
        try {
            return Integer.parseInt(v);
        } catch (NumberFormatException e) {
            throw new UsageException("--" + option + ": '" + v + "' is not an integer");
        }
    }

    /** Throws naming the options the command did not read. */
    void rejectUnused() {
        for (String o : options.keySet()) {
            if (!used.contains(o)) throw new UsageException("unknown option --" + o);
        }
    }
}
