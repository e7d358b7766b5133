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
    void theLargeStudyTakesItsStoreAndBudgetsAndRunsOnlyWhenNamed() {
        BenchOptions o = BenchOptions.parse(new String[0]);
        assertEquals(LargeStore.defaults(), o.large());
        assertEquals(Path.of("..", "large", "cells.ome.zarr"), o.large().store());
        assertEquals(4L << 30, o.large().hostBudgetBytes());
        assertEquals(1L << 30, o.large().gpuBudgetBytes());
        o = BenchOptions.parse(
                new String[] {"--store", "/tmp/s.ome.zarr", "--host-budget", "512", "--gpu-budget", "64.5"});
        assertEquals(new LargeStore(Path.of("/tmp/s.ome.zarr"), 512L << 20, 64L * 1048576 + 524288), o.large());
        for (String bad : new String[] {"0", "-3", "lots", "NaN"}) {
            IllegalArgumentException e = assertThrows(
                    IllegalArgumentException.class, () -> BenchOptions.parse(new String[] {"--host-budget", bad}));
            assertTrue(e.getMessage().contains("--host-budget"), e.getMessage());
        }
        Study large = Benchmark.STUDIES.stream()
                .filter(s -> s.name().equals("large"))
                .findFirst()
                .orElseThrow();
        assertFalse(large.byDefault(), "its store takes an hour to make");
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
