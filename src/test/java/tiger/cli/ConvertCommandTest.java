package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.Volume;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * {@code ./tiger convert} as a user runs it, then {@code ./tiger info} and {@link Volumes#read} on the folder it
 * wrote: level 0 equals the input voxel for voxel, level 1 the 2×2×2 mean computed here (rounded half up), on a
 * synthetic big-endian uint16 volume with odd dims and on the bundled engine CT.
 */
class ConvertCommandTest {
    @TempDir
    Path dir;

    @Test
    void aSyntheticVolumeConvertsAndReadsBackExact() throws Exception {
        int nx = 150, ny = 97, nz = 71;
        ByteBuffer raw = ByteBuffer.allocate(nx * ny * nz * 2).order(ByteOrder.BIG_ENDIAN);
        for (int n = 0; n < nx * ny * nz; n++) raw.putShort((short) ((n * 2654435761L) >>> 16));
        Path in = dir.resolve("v.raw"), out = dir.resolve("v.ome.zarr");
        Files.write(in, raw.array());
        String[] volume = {"--volume", in.toString(), "--raw", "150", "97", "71", "uint16", "be", "0.5", "0.7", "1.3"};
        CliRun convert = CliRun.of(CliRun.concat(new String[] {"convert", "--out", out.toString()}, volume));
        assertEquals(0, convert.code(), convert.err());
        JsonObject o = JsonParser.parseString(convert.out()).getAsJsonObject();
        assertEquals("[[150,97,71],[75,49,36],[38,25,18]]", o.get("levels").toString());
        Volume source = Volumes.read(
                in,
                ReadOptions.builder()
                        .raw(nx, ny, nz, tiger.volume.VoxelType.UINT16, ByteOrder.BIG_ENDIAN, 0.5, 0.7, 1.3)
                        .build());
        Volume level0 = Volumes.read(out);
        assertEquals(source.toString(), level0.toString());
        assertEquals(source.data(), level0.data());
        assertIsTheMean(source, Volumes.read(out, ReadOptions.builder().level(1).build()));
        CliRun info = CliRun.of("info", "--volume", out.toString(), "--level", "1");
        assertEquals(0, info.code(), info.err());
        JsonObject i = JsonParser.parseString(info.out()).getAsJsonObject();
        assertEquals("[75,49,36]", i.get("dims").toString());
        assertEquals("[1.0,1.4,2.6]", i.get("spacing").toString());
    }

    @Test
    void theEngineConvertsAndReadsBackExact() throws Exception {
        Path out = dir.resolve("engine.ome.zarr");
        CliRun convert = CliRun.of(
                "convert",
                "--volume",
                DemoCommand.DATASET.toString(),
                "--raw",
                "256",
                "256",
                "128",
                "uint8",
                "le",
                "--out",
                out.toString());
        assertEquals(0, convert.code(), convert.err());
        assertTrue(convert.out().contains("\"levels\":[[256,256,128],[128,128,64],[64,64,32]]"), convert.out());
        Volume engine = DemoCommand.engine();
        assertEquals(engine.data(), Volumes.read(out).data());
        assertIsTheMean(engine, Volumes.read(out, ReadOptions.builder().level(1).build()));
        CliRun again = CliRun.of("convert", "--volume", out.toString(), "--out", out.toString());
        assertEquals(1, again.code());
        assertTrue(again.err().contains("exists already; give --out a new folder"), again.err());
        CliRun missing = CliRun.of("info", "--volume", out.toString(), "--level", "3");
        assertTrue(missing.err().contains("has levels 0 to 2, not 3 (--level N)"), missing.err());
    }

    /** Level 1 against the mean of each 2×2×2 block of level 0 (fewer at odd far edges), rounded half up. */
    private static void assertIsTheMean(Volume fine, Volume coarse) {
        assertEquals((fine.nx() + 1) / 2, coarse.nx());
        assertEquals(2 * fine.sx(), coarse.sx());
        assertEquals(2 * fine.sz(), coarse.sz());
        for (int k = 0; k < coarse.nz(); k++) {
            for (int j = 0; j < coarse.ny(); j++) {
                for (int i = 0; i < coarse.nx(); i++) {
                    long sum = 0;
                    int n = 0;
                    for (int z = 2 * k; z < Math.min(2 * k + 2, fine.nz()); z++) {
                        for (int y = 2 * j; y < Math.min(2 * j + 2, fine.ny()); y++) {
                            for (int x = 2 * i; x < Math.min(2 * i + 2, fine.nx()); x++, n++)
                                sum += (long) fine.stored(fine.index(x, y, z));
                        }
                    }
                    long expected = (2 * sum + n) / (2L * n); // round half up, in integers
                    assertEquals(
                            expected, (long) coarse.stored(coarse.index(i, j, k)), "voxel " + i + "," + j + "," + k);
                }
            }
        }
    }
}
