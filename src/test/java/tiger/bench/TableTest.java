package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TableTest {
    private static Table sample() {
        return new Table("dataset", "note", "ms")
                .row("engine", "plain", 61.25)
                .row("bunny_ct", "a, \"quoted\" | cell", 7);
    }

    @Test
    void csvQuotesFieldsWithCommasQuotesAndLineBreaks(@TempDir Path dir) throws Exception {
        String expected = "dataset,note,ms\nengine,plain,61.25\nbunny_ct,\"a, \"\"quoted\"\" | cell\",7\n";
        assertEquals(expected, sample().csv());
        Path file = dir.resolve("t.csv");
        sample().writeCsv(file);
        assertEquals(expected, Files.readString(file));
        assertEquals("x\n\"two\nlines\"\n", new Table("x").row("two\nlines").csv());
    }

    @Test
    void markdownEscapesPipes() {
        assertEquals(
                "| dataset | note | ms |\n|---|---|---|\n| engine | plain | 61.25 |\n"
                        + "| bunny_ct | a, \"quoted\" \\| cell | 7 |\n",
                sample().markdown());
    }

    @Test
    void textAlignsColumnsUnderAnUnderlinedHeader() {
        assertEquals(
                "a     bb\n----  --\nlong  1\nx     22\n",
                new Table("a", "bb").row("long", 1).row("x", 22).text());
    }

    @Test
    void rowsMustFitTheHeader() {
        assertThrows(IllegalArgumentException.class, () -> new Table("a", "b").row("only one"));
        assertThrows(IllegalArgumentException.class, Table::new);
    }
}
