package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.SyntheticVolumes;
import tiger.volume.zarr.OmeZarrWriter;

/**
 * {@code ./tiger view}'s streaming options, refused before any window opens (so no display is needed): a host budget
 * that holds no brick names the store and {@code --host-budget}; the budgets with a volume read whole (here a store's
 * {@code --level 1}) name both options and what they go with.
 */
class ViewCommandTest {
    @Test
    void theStreamingBudgetsAreCheckedBeforeAWindowOpens(@TempDir Path dir) throws Exception {
        Path store = dir.resolve("ml.ome.zarr");
        OmeZarrWriter.write(SyntheticVolumes.marschnerLobb(), store);
        CliRun tiny = CliRun.of("view", store.toString(), "--host-budget", "0.1");
        assertEquals(2, tiny.code(), tiny.out() + tiny.err());
        assertTrue(
                tiny.err().contains(store.toRealPath().toString()) && tiny.err().contains("--host-budget"), tiny.err());
        CliRun whole = CliRun.of("view", store.toString(), "--level", "1", "--gpu-budget", "64");
        assertEquals(2, whole.code(), whole.out() + whole.err());
        assertTrue(whole.err().contains("--host-budget and --gpu-budget go with an OME-Zarr"), whole.err());
        CliRun negative = CliRun.of("view", store.toString(), "--gpu-budget", "-1");
        assertEquals(2, negative.code(), negative.err());
        assertTrue(negative.err().contains("--gpu-budget must be a positive number of MiB"), negative.err());
    }
}
