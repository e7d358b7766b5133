package tiger.core;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * One shader stage's source, assembled from files under {@code src/main/resources/shaders}: the route's version
 * header, the variant's {@code #define}s, then the file with each {@code #include "piece.glsl"} expanded once.
 * {@code #include NAME} includes the file a define names, {@code NAME = "piece.glsl"} with the quotes: that is how a
 * variant picks one of several pieces (the ray caster's compositing scheme). GLSL has no strings, so such a define
 * selects a file only and is not written into the source.
 * Every file gets a {@code #line 1 N} directive with its own source-string number N, so the driver's log names
 * real lines, and {@link #mapLog} turns {@code N:line} back into file names.
 */
public final class ShaderSource {
    private static final String ROOT = "shaders/";
    private static final Pattern INCLUDE = Pattern.compile("^\\s*#include\\s+(?:\"([^\"]+)\"|(\\w+))\\s*$");
    private static final Pattern QUOTED = Pattern.compile("\"([^\"]+)\"");
    /** Mesa writes {@code 0:12(5): error}, other drivers {@code ERROR: 0:12: ...}. */
    private static final Pattern LOG_LOCATION = Pattern.compile("(?<![\\w.])(\\d+):(\\d+)(\\(\\d+\\))?");

    private final String text;
    private final List<String> files;

    private ShaderSource(String text, List<String> files) {
        this.text = text;
        this.files = files;
    }

    /**
     * Assembles {@code path} (relative to the shaders folder) for a route header with the given defines.
     * @param path the shader file
     * @param header the route's {@link GLRoute#glslHeader()}
     * @param defines {@code #define}s, name to value
     * @return the assembled source
     * @throws ShaderException if the file or one of its includes is missing
     */
    public static ShaderSource load(String path, String header, Map<String, String> defines) {
        List<String> files = new ArrayList<>();
        StringBuilder out = new StringBuilder(header);
        Map<String, String> selected = new LinkedHashMap<>();
        for (Map.Entry<String, String> d : new LinkedHashMap<>(defines).entrySet()) {
            Matcher quoted = QUOTED.matcher(d.getValue());
            if (quoted.matches()) {
                selected.put(d.getKey(), quoted.group(1));
            } else {
                out.append("#define ")
                        .append(d.getKey())
                        .append(' ')
                        .append(d.getValue())
                        .append('\n');
            }
        }
        expand(path, null, 0, selected, files, new HashSet<>(), out);
        return new ShaderSource(out.toString(), List.copyOf(files));
    }

    private static void expand(
            String path,
            String includer,
            int includerLine,
            Map<String, String> selected,
            List<String> files,
            Set<String> seen,
            StringBuilder out) {
        if (!seen.add(path)) return; // each piece once, which also breaks include cycles
        String body = read(path, includer, includerLine);
        int index = files.size();
        files.add(path);
        out.append("#line 1 ").append(index).append('\n');
        String[] lines = body.split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            Matcher m = INCLUDE.matcher(lines[i]);
            if (m.matches()) {
                String piece = m.group(1) != null ? m.group(1) : selected.get(m.group(2));
                if (piece == null) {
                    throw new ShaderException(ROOT + path + ":" + (i + 1) + ": #include " + m.group(2)
                            + " names no file: define " + m.group(2) + " as \"piece.glsl\"");
                }
                expand(piece, path, i + 1, selected, files, seen, out);
                out.append("#line ").append(i + 2).append(' ').append(index).append('\n');
            } else {
                out.append(lines[i]).append('\n');
            }
        }
    }

    private static String read(String path, String includer, int includerLine) {
        try (InputStream in = ShaderSource.class.getClassLoader().getResourceAsStream(ROOT + path)) {
            if (in == null) {
                String from = includer == null ? "" : " (included from " + ROOT + includer + ":" + includerLine + ")";
                throw new ShaderException(ROOT + path + ": shader file not found" + from);
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8).replace("\r\n", "\n");
        } catch (IOException e) {
            throw new ShaderException(ROOT + path + ": cannot read shader file: " + e.getMessage());
        }
    }

    /** {@return the text handed to the driver} */
    public String text() {
        return text;
    }

    /**
     * Rewrites a driver log so that each {@code N:line} location reads {@code shaders/file:line}.
     * @param log the driver's log
     * @return the log with source locations
     */
    public String mapLog(String log) {
        Matcher m = LOG_LOCATION.matcher(log);
        StringBuilder sb = new StringBuilder();
        while (m.find()) {
            int file = Integer.parseInt(m.group(1));
            String replacement = file < files.size() ? ROOT + files.get(file) + ":" + m.group(2) : m.group();
            m.appendReplacement(sb, Matcher.quoteReplacement(replacement));
        }
        m.appendTail(sb);
        return sb.toString();
    }
}
