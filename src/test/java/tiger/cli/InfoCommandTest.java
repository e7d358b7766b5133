package tiger.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;
import tiger.volume.zarr.HostileServer;
import tiger.volume.zarr.OmeZarrWriter;

/** {@code ./tiger info} on headerless floats: the reader's warnings and {@code --replace-nan} as a user meets them. */
class InfoCommandTest {
    @Test
    void aNaNVoxelFailsNamingTheOptionAndReadsWithIt(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("v.raw");
        ByteBuffer b = ByteBuffer.allocate(4 * 4).order(ByteOrder.LITTLE_ENDIAN);
        b.putFloat(1).putFloat(Float.NaN).putFloat(3).putFloat(Float.POSITIVE_INFINITY);
        Files.write(file, b.array());
        String[] raw = {"info", "--volume", file.toString(), "--raw", "2", "2", "1", "float32", "le"};
        CliRun failed = CliRun.of(raw);
        assertEquals(1, failed.code());
        assertTrue(failed.err().contains("--replace-nan VALUE"), failed.err());
        String[] replaced = java.util.Arrays.copyOf(raw, raw.length + 2);
        replaced[raw.length] = "--replace-nan";
        replaced[raw.length + 1] = "-7";
        JsonObject o = JsonParser.parseString(runOk(replaced)).getAsJsonObject();
        assertEquals(-7, o.get("min").getAsDouble());
        assertEquals(3, o.get("max").getAsDouble());
        assertEquals((1 - 7 + 3 - 7) / 4.0, o.get("mean").getAsDouble());
        assertEquals(0, o.getAsJsonArray("warnings").size());
    }

    @Test
    void aNiftiPixdimOfZeroIsAWarningInTheJson(@TempDir Path dir) throws Exception {
        JsonObject o = info(oneVoxelNifti(dir, h -> h.putFloat(80, 0)));
        assertEquals(
                "pixdim[1] is 0.0: spacing read as 1",
                o.getAsJsonArray("warnings").get(0).getAsString());
        assertTrue(o.get("affine") == null, "no qform or sform, no affine");
    }

    @Test
    void anAffineIsPrintedWithItsOrientationCode(@TempDir Path dir) throws Exception {
        JsonObject o = info(oneVoxelNifti(
                dir,
                h -> h.putShort(254, (short) 1)
                        .putFloat(280, -2)
                        .putFloat(300, 3)
                        .putFloat(320, -4)
                        .putFloat(324, 9)));
        assertEquals("LAI", o.get("orientation").getAsString());
        assertEquals(
                "[[-2.0,0.0,0.0,0.0],[0.0,3.0,0.0,0.0],[0.0,0.0,-4.0,9.0],[0.0,0.0,0.0,1.0]]",
                o.get("affine").toString());
    }

    @Test
    void aFolderOfTwoSeriesListsThemAndReadsTheLargest(@TempDir Path dir) throws Exception {
        Path shared = Path.of(System.getProperty("tiger.shared", "../shared"), "datasets");
        Path vhf = shared.resolve("vhf_head_ct/dicom"), tcia = shared.resolve("tcia_dicom_stack/dicom");
        org.junit.jupiter.api.Assumptions.assumeTrue(
                Files.isDirectory(vhf) && Files.isDirectory(tcia),
                "shared datasets vhf_head_ct and tcia_dicom_stack missing under " + shared.toAbsolutePath());
        for (Path folder : new Path[] {vhf, tcia}) {
            try (var files = Files.list(folder)) {
                for (Path f : (Iterable<Path>) files::iterator) {
                    Files.createSymbolicLink(
                            dir.resolve(folder.getParent().getFileName() + "-" + f.getFileName()), f.toAbsolutePath());
                }
            }
        }
        JsonObject o = info(dir);
        assertEquals(117, o.getAsJsonArray("dims").get(2).getAsInt(), "the largest series");
        assertEquals(2, o.getAsJsonArray("series").size());
        long frames = 0;
        for (var s : o.getAsJsonArray("series"))
            frames += s.getAsJsonObject().get("frames").getAsLong();
        assertEquals(120, frames);
    }

    @Test
    void frameAndSeriesOptionsAreCheckedAndPassedOn(@TempDir Path dir) throws Exception {
        assertEquals(2, CliRun.of("info", "--volume", "x.nii", "--frame", "-1").code());
        CliRun noSuchSeries = CliRun.of("info", "--volume", dir.toString(), "--series", "1.2.3");
        assertEquals(1, noSuchSeries.code());
        assertTrue(noSuchSeries.err().contains("holds no DICOM images"), noSuchSeries.err());
        Path raw = dir.resolve("v.raw");
        Files.write(raw, new byte[8]);
        CliRun frame =
                CliRun.of("info", "--volume", raw.toString(), "--raw", "2", "2", "2", "uint8", "le", "--frame", "1");
        assertEquals(1, frame.code());
        assertTrue(frame.err().contains("holds one volume; --frame 1"), frame.err());
        CliRun series =
                CliRun.of("info", "--volume", raw.toString(), "--raw", "2", "2", "2", "uint8", "le", "--series", "1.2");
        assertTrue(series.err().contains("--series 1.2 picks a series"), series.err());
    }

    /** A NIfTI-1 file of one uint8 voxel, unit spacing, its header then changed by {@code patch}. */
    private static Path oneVoxelNifti(Path dir, java.util.function.Consumer<ByteBuffer> patch) throws Exception {
        Path file = dir.resolve("v.nii");
        ByteBuffer h = ByteBuffer.allocate(352 + 2).order(ByteOrder.LITTLE_ENDIAN);
        h.putInt(0, 348)
                .putShort(40, (short) 3)
                .putShort(42, (short) 1)
                .putShort(44, (short) 1)
                .putShort(46, (short) 1);
        h.putShort(70, (short) 2)
                .putShort(72, (short) 8)
                .putFloat(80, 1)
                .putFloat(84, 1)
                .putFloat(88, 1);
        h.putFloat(108, 352).put(344, (byte) 'n').put(345, (byte) '+').put(346, (byte) '1');
        patch.accept(h);
        Files.write(file, java.util.Arrays.copyOf(h.array(), 353));
        return file;
    }

    /** A pyramid written to a folder and served from 127.0.0.1: each level's info over HTTP is the folder's. */
    @Test
    void anOmeZarrUrlReadsAsItsFolderLevelByLevel(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("image.ome.zarr");
        List<Volume> levels =
                OmeZarrWriter.write(SyntheticVolumes.generate(80, 72, 70, (i, j, k) -> i + 2 * j - 3 * k), folder);
        assertTrue(levels.size() >= 2, "the pyramid has levels to pick from");
        try (HostileServer server = new HostileServer(folder)) {
            for (int level = 0; level < levels.size(); level++) {
                String n = Integer.toString(level);
                JsonObject local = JsonParser.parseString(runOk("info", "--volume", folder.toString(), "--level", n))
                        .getAsJsonObject();
                JsonObject remote = JsonParser.parseString(
                                runOk("info", "--volume", server.base().toString(), "--level", n))
                        .getAsJsonObject();
                for (String key : new String[] {"dims", "spacing", "type", "min", "max", "mean"})
                    assertEquals(local.get(key), remote.get(key), key + " of level " + level);
                assertEquals(server.base().toString(), remote.get("file").getAsString());
            }
            CliRun frame = CliRun.of("info", "--volume", server.base().toString(), "--frame", "1");
            assertEquals(1, frame.code());
            assertTrue(frame.err().contains(server.base() + ": is an OME-Zarr store over http(s)"), frame.err());
        }
    }

    private static JsonObject info(Path file) {
        return JsonParser.parseString(runOk("info", "--volume", file.toString()))
                .getAsJsonObject();
    }

    private static String runOk(String... argv) {
        CliRun r = CliRun.of(argv);
        assertEquals(0, r.code(), r.err());
        return r.out().strip();
    }
}
