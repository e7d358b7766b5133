package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;

class BenchOptionsTest {
    @Test
    void defaultsToAFullRunOfEveryStudy() {
        BenchOptions o = BenchOptions.parse(new String[0]);
        assertFalse(o.quick());
        assertNull(o.out());
        assertEquals(List.of(), o.studies());
        assertFalse(o.help());
    }

    @Test
    void parsesQuickOutAndRepeatedOrCommaSeparatedStudies() {
        BenchOptions o = BenchOptions.parse(
                new String[] {"--quick", "--out", "r/x", "--study", "schemes,error", "--study", "vtk"});
        assertTrue(o.quick());
        assertEquals(Path.of("r/x"), o.out());
        assertEquals(List.of("schemes", "error", "vtk"), o.studies());
    }

    @Test
    void refusesUnknownArgumentsAndMissingValues() {
        assertThrows(IllegalArgumentException.class, () -> BenchOptions.parse(new String[] {"--fast"}));
        assertThrows(IllegalArgumentException.class, () -> BenchOptions.parse(new String[] {"--out"}));
        assertThrows(IllegalArgumentException.class, () -> BenchOptions.parse(new String[] {"--study", "--quick"}));
    }

    @Test
    void everyStudyHasAUniqueName() {
        List<String> names = Benchmark.STUDIES.stream().map(Study::name).toList();
        assertEquals(names.size(), names.stream().distinct().count());
        assertEquals(2, Benchmark.run(new String[] {"--study", "nonesuch"}));
    }
}
