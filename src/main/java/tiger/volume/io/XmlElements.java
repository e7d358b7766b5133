package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import tiger.volume.VolumeException;

/**
 * The start tags of a VTK XML file, scanned without an XML parser because the raw data that may follow
 * {@code <AppendedData encoding="raw">_} is not XML. Keeps each element's name, parent, attributes and the file
 * offset where its content begins; skips content, comments and declarations; stops after the appended data's
 * underscore. It reads the XML that VTK writes, not XML at large: no DTD, no CDATA, the five predefined entities.
 */
final class XmlElements {
    /** One start tag. */
    record Element(String name, String parent, Map<String, String> attributes, long contentOffset) {
        String attribute(String key, String absent) {
            return attributes.getOrDefault(key, absent);
        }
    }

    private static final String APPENDED = "AppendedData";
    private static final int MAX_TAG = 1 << 16;
    private static final int MAX_ELEMENTS = 1 << 16;

    private final Path file;
    private final InputStream in;
    private final List<Element> elements = new ArrayList<>();
    private long position;
    private long appendedOffset = -1;

    private XmlElements(Path file, InputStream in) {
        this.file = file;
        this.in = in;
    }

    static XmlElements scan(Path file) throws VolumeException {
        try (InputStream in = VolumeFiles.open(file)) {
            XmlElements scan = new XmlElements(file, in);
            scan.run();
            return scan;
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }

    List<Element> elements() {
        return elements;
    }

    /** The offset of the first byte after AppendedData's underscore, or -1 when there is none. */
    long appendedOffset() {
        return appendedOffset;
    }

    private void run() throws IOException, VolumeException {
        Deque<String> open = new ArrayDeque<>();
        for (int c; (c = next()) >= 0; ) {
            if (c != '<') continue;
            c = next();
            if (c == '?') {
                skipPast("?>");
            } else if (c == '!') {
                skipPast(next() == '-' ? "-->" : ">");
            } else if (c == '/') {
                String name = text(">").trim();
                if (!name.equals(open.peek()))
                    throw error("end tag </" + name + "> does not close <" + open.peek() + ">");
                open.pop();
            } else {
                if (elements.size() == MAX_ELEMENTS) throw error("has more than " + MAX_ELEMENTS + " elements");
                String tag = (char) c + text(">");
                boolean empty = tag.endsWith("/");
                Element element = parse(empty ? tag.substring(0, tag.length() - 1) : tag, open.peek());
                elements.add(element);
                if (element.name().equals(APPENDED)) {
                    skipPast("_");
                    appendedOffset = position;
                    return;
                }
                if (!empty) open.push(element.name());
            }
        }
    }

    private Element parse(String tag, String parent) throws VolumeException {
        String[] nameAndRest = tag.trim().split("\\s+", 2);
        Map<String, String> attributes = new HashMap<>();
        String rest = nameAndRest.length > 1 ? nameAndRest[1].trim() : "";
        while (!rest.isEmpty()) {
            int equals = rest.indexOf('=');
            if (equals <= 0 || equals + 1 >= rest.length()) throw error("tag <" + tag + "> has a malformed attribute");
            String name = rest.substring(0, equals).trim();
            String value = rest.substring(equals + 1).trim();
            char quote = value.charAt(0);
            int close = value.indexOf(quote, 1);
            if ((quote != '"' && quote != '\'') || close < 0)
                throw error("tag <" + tag + "> has an unquoted attribute");
            attributes.put(name, unescape(value.substring(1, close)));
            rest = value.substring(close + 1).trim();
        }
        return new Element(nameAndRest[0], parent, attributes, position);
    }

    private static String unescape(String value) {
        return value.replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&quot;", "\"")
                .replace("&apos;", "'")
                .replace("&amp;", "&");
    }

    /** The text up to {@code end}, which is consumed. */
    private String text(String end) throws IOException, VolumeException {
        StringBuilder text = new StringBuilder();
        while (!endsWith(text, end)) {
            int c = next();
            if (c < 0) throw error("ends inside a tag");
            if (text.length() == MAX_TAG)
                throw error("has a tag longer than " + MAX_TAG + " characters at byte " + position);
            text.append((char) c);
        }
        return text.substring(0, text.length() - end.length());
    }

    /** Skips past the next {@code end}, keeping only as many characters as it is long. */
    private void skipPast(String end) throws IOException, VolumeException {
        StringBuilder last = new StringBuilder();
        while (!endsWith(last, end)) {
            int c = next();
            if (c < 0) throw error("ends before '" + end + "'");
            if (last.length() == end.length()) last.deleteCharAt(0);
            last.append((char) c);
        }
    }

    private static boolean endsWith(StringBuilder text, String end) {
        int from = text.length() - end.length();
        return from >= 0 && text.indexOf(end, from) == from;
    }

    private int next() throws IOException {
        int c = in.read();
        if (c >= 0) position++;
        return c;
    }

    private VolumeException error(String problem) {
        return new VolumeException(file, problem);
    }
}
