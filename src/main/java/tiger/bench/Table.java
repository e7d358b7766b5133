package tiger.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A table of text cells under a header, written three ways from one model: CSV for tools (RFC 4180 quoting),
 * Markdown for the report, aligned text for the console. Cells are {@link String#valueOf} of what is added, so
 * numbers meant for people are formatted by the caller ({@link Formats}) and numbers meant for tools are not.
 */
public final class Table {
    private final List<String> header;
    private final List<List<String>> rows = new ArrayList<>();

    public Table(String... header) {
        if (header.length == 0) throw new IllegalArgumentException("a table needs at least one column");
        this.header = List.of(header);
    }

    /** Adds a row of exactly one cell per column. */
    public Table row(Object... cells) {
        if (cells.length != header.size()) {
            throw new IllegalArgumentException(
                    "row of " + cells.length + " cells in a table of " + header.size() + " columns");
        }
        rows.add(Arrays.stream(cells).map(String::valueOf).toList());
        return this;
    }

    public int rowCount() {
        return rows.size();
    }

    public String csv() {
        StringBuilder out = new StringBuilder();
        for (List<String> line : lines()) {
            out.append(String.join(",", line.stream().map(Table::csvCell).toList()))
                    .append('\n');
        }
        return out.toString();
    }

    public void writeCsv(Path file) throws IOException {
        Files.writeString(file, csv());
    }

    public String markdown() {
        StringBuilder out = new StringBuilder();
        markdownLine(out, header);
        out.append('|');
        for (int c = 0; c < header.size(); c++) out.append("---|");
        out.append('\n');
        for (List<String> row : rows) markdownLine(out, row);
        return out.toString();
    }

    /** Columns padded to their widest cell, two spaces apart, the header underlined. */
    public String text() {
        int[] width = new int[header.size()];
        for (List<String> line : lines()) {
            for (int c = 0; c < width.length; c++)
                width[c] = Math.max(width[c], line.get(c).length());
        }
        StringBuilder out = new StringBuilder();
        textLine(out, header, width);
        textLine(out, Arrays.stream(width).mapToObj("-"::repeat).toList(), width);
        for (List<String> row : rows) textLine(out, row, width);
        return out.toString();
    }

    private List<List<String>> lines() {
        List<List<String>> all = new ArrayList<>(rows.size() + 1);
        all.add(header);
        all.addAll(rows);
        return all;
    }

    private static String csvCell(String cell) {
        boolean quote = cell.contains(",") || cell.contains("\"") || cell.contains("\n") || cell.contains("\r");
        return quote ? "\"" + cell.replace("\"", "\"\"") + "\"" : cell;
    }

    private static void markdownLine(StringBuilder out, List<String> cells) {
        out.append('|');
        for (String cell : cells)
            out.append(' ').append(cell.replace("|", "\\|").replace("\n", " ")).append(" |");
        out.append('\n');
    }

    private static void textLine(StringBuilder out, List<String> cells, int[] width) {
        StringBuilder line = new StringBuilder();
        for (int c = 0; c < cells.size(); c++) {
            if (c > 0) line.append("  ");
            line.append(cells.get(c)).append(" ".repeat(width[c] - cells.get(c).length()));
        }
        out.append(line.toString().stripTrailing()).append('\n');
    }
}
