package tiger.volume.brick;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.zarr.LocalStore;
import tiger.volume.zarr.OmeZarr;
import tiger.volume.zarr.OmeZarrWriter;

/**
 * Bricks read from an OME-Zarr pyramid equal the levels in memory, exactly: every brick (payload 62, apron 1, so
 * 64³ boxes from b·62 − 1, crossing the store's 64³ chunk borders and clamped at the faces) of every level, for
 * every voxel type, over odd dims. Neighbouring bricks share their decoded chunks, from 4 threads at once, so each
 * chunk is read once. A missing chunk reads as the array's fill value; levels whose shape and scale
 * disagree, and a corrupt chunk, are refused naming the store, the level or the chunk.
 */
class OmeZarrBrickSourceTest {
    private static final int P = 62;

    @TempDir
    Path dir;

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void everyBrickOfEveryLevelEqualsTheLevelInMemory(VoxelType type) {
        Volume v = TestVolumes.random(131, 70, 67, type, 1, 0);
        List<Volume> levels = OmeZarrWriter.write(v, dir.resolve("s.ome.zarr"));
        OmeZarrBrickSource source = OmeZarrBrickSource.open(new LocalStore(dir.resolve("s.ome.zarr")));
        assertEquals(3, source.levelCount());
        assertEquals(type, source.type());
        assertArrayEquals(new double[] {4, 4, 4}, source.scale(2));
        BrickLayout layout = BrickLayout.of(source, P);
        int[] size = layout.boxSize();
        for (int l = 0; l < levels.size(); l++) {
            Volume level = levels.get(l);
            assertArrayEquals(new int[] {level.nx(), level.ny(), level.nz()}, source.dimensions(l));
            for (int[] origin : Boxes.brickOrigins(layout, l)) {
                assertArrayEquals(
                        Boxes.clamped(level, origin, size),
                        Boxes.read(source, l, origin, size),
                        type + " level " + l + " brick at " + Arrays.toString(origin));
            }
        }
    }

    @Test
    void neighbouringBricksShareTheirChunksWhichAreReadOnce() throws InterruptedException {
        Path store = dir.resolve("n.ome.zarr");
        Volume v = TestVolumes.random(131, 70, 67, VoxelType.UINT16, 1, 0);
        OmeZarrWriter.write(v, store);
        OmeZarr image = OmeZarr.open(new LocalStore(store));
        BrickLayout layout = BrickLayout.of(new OmeZarrBrickSource(image, "n", 0), P);
        int[] size = layout.boxSize();
        List<int[]> bricks = Boxes.brickOrigins(layout, 0); // 3×2×2 bricks, 3×2×2 chunks
        OmeZarrBrickSource uncached = new OmeZarrBrickSource(image, "n", 0);
        for (int[] origin : bricks) Boxes.read(uncached, 0, origin, size);
        // along x the bricks overlap chunks {0}, {0, 1}, {1, 2}; along y and z {0}, {0, 1}: 5·3·3 reads
        assertEquals(45, uncached.chunkReads());
        OmeZarrBrickSource cached = new OmeZarrBrickSource(image, "n", 64 << 20);
        Thread[] threads = new Thread[4];
        for (int t = 0; t < threads.length; t++) {
            threads[t] = new Thread(() -> {
                for (int[] origin : bricks) {
                    assertArrayEquals(Boxes.clamped(v, origin, size), Boxes.read(cached, 0, origin, size));
                }
            });
            threads[t].start();
        }
        for (Thread t : threads) t.join();
        assertEquals(12, cached.chunkReads(), "4 threads reading every brick fetch each of the 12 chunks once");
    }

    @Test
    void aMissingChunkReadsAsTheFillValue() throws IOException {
        Volume.Builder b = Volume.builder(100, 80, 70, VoxelType.UINT16);
        ByteBuffer data = b.allocate();
        for (int n = 0; n < 100 * 80 * 70; n++) {
            int x = n % 100, y = n / 100 % 80, z = n / 8000;
            data.putShort(2 * n, (short) (x < 64 && y < 64 && z < 64 ? 0 : 1000 + x + y + z));
        }
        Path store = dir.resolve("f.ome.zarr");
        OmeZarrWriter.write(b.build(), store);
        assertFalse(Files.exists(store.resolve("0/0.0.0")), "the all-zero chunk is left out");
        Path zarray = store.resolve("0/.zarray");
        Files.writeString(zarray, Files.readString(zarray).replace("\"fill_value\":0", "\"fill_value\":7"));
        OmeZarrBrickSource source = OmeZarrBrickSource.open(new LocalStore(store));
        ByteBuffer box = ByteBuffer.wrap(Boxes.read(source, 0, new int[] {62, 0, 0}, new int[] {4, 1, 1}))
                .order(java.nio.ByteOrder.LITTLE_ENDIAN);
        // x 62 and 63 lie in the missing chunk, 64 and 65 in chunk 0.0.1, which holds 1000 + x
        assertArrayEquals(
                new short[] {7, 7, 1064, 1065},
                new short[] {box.getShort(0), box.getShort(2), box.getShort(4), box.getShort(6)});
    }

    @Test
    void levelsWhoseShapeDisagreesWithTheirScaleAreRefused() throws IOException {
        Path store = dir.resolve("l.ome.zarr");
        OmeZarrWriter.write(TestVolumes.random(131, 70, 67, VoxelType.UINT8, 1, 0), store);
        Path zarray = store.resolve("1/.zarray");
        Files.writeString(zarray, Files.readString(zarray).replace("\"shape\":[34,35,66]", "\"shape\":[34,35,132]"));
        VolumeException e = assertThrows(VolumeException.class, () -> OmeZarrBrickSource.open(new LocalStore(store)));
        assertTrue(
                e.getMessage().startsWith(store.toRealPath() + ": level 1 ('1') is 132x35x34 voxels of"),
                e.getMessage());
        assertTrue(e.getMessage().contains("does not span level 0's 131x70x67 voxels"), e.getMessage());
    }

    @Test
    void aCorruptChunkIsReportedNamingTheStoreAndTheChunk() throws IOException {
        Path store = dir.resolve("c.ome.zarr");
        OmeZarrWriter.write(TestVolumes.random(70, 70, 70, VoxelType.INT16, 1, 0), store);
        Files.write(store.resolve("0/1.0.1"), new byte[] {1, 2, 3, 4});
        OmeZarrBrickSource source = OmeZarrBrickSource.open(new LocalStore(store));
        Boxes.read(source, 0, new int[] {-1, -1, -1}, new int[] {64, 64, 64}); // chunk 0.0.0 only
        VolumeException e = assertThrows(
                VolumeException.class, () -> Boxes.read(source, 0, new int[] {61, -1, 61}, new int[] {64, 64, 64}));
        assertTrue(
                e.getMessage().startsWith(store.toRealPath() + ": chunk '0/1.0.1' corrupt zlib data"), e.getMessage());
    }
}
