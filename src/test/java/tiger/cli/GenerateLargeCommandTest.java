package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.bench.SyntheticPyramid;
import tiger.volume.Volume;
import tiger.volume.io.Volumes;

/**
 * {@code ./tiger generate-large --size}: writes a store that Tiger reads back as the generator's values, reports
 * its levels and counts as JSON, and refuses a bad size or an existing folder with the option to fix.
 */
class GenerateLargeCommandTest {
    @TempDir
    Path dir;

    @Test
    void aSmallStoreIsWrittenReportedAndReadBack() {
        Path out = dir.resolve("g.ome.zarr");
        CliRun run = CliRun.of("generate-large", "--out", out.toString(), "--size", "90", "70", "65", "--threads", "1");
        assertEquals(0, run.code(), run.err());
        JsonObject o = JsonParser.parseString(run.out()).getAsJsonObject();
        assertEquals("[[90,70,65],[45,35,33]]", o.get("levels").toString());
        assertEquals(
                2 * 2 * 2 + 1,
                o.get("chunksWritten").getAsLong() + o.get("chunksOmitted").getAsLong());
        Volume level0 = Volumes.read(out);
        assertEquals(
                SyntheticPyramid.value(45, 35, 32, new int[] {90, 70, 65}), level0.stored(level0.index(45, 35, 32)));
        assertTrue(level0.max() > 2000, "cells are there: " + level0.max());

        CliRun again = CliRun.of("generate-large", "--out", out.toString(), "--size", "90", "70", "65");
        assertEquals(1, again.code());
        assertTrue(again.err().contains("exists already; give --out a new folder"), again.err());
        CliRun bad = CliRun.of("generate-large", "--out", dir.resolve("b").toString(), "--size", "90", "0", "65");
        assertEquals(2, bad.code());
        assertTrue(bad.err().contains("--size takes three sizes of at least 1"), bad.err());
    }
}
