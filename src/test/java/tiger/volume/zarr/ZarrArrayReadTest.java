package tiger.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.file.Path;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * Zarr v2 arrays written by {@link ZarrFixture} in every dtype, byte order and codec, with chunks that do not divide
 * the shape and one chunk left out, read back exact: every voxel equals what was written, the missing chunk's voxels
 * the fill value; chunks read one at a time (and asynchronously) equal the stored chunk.
 */
class ZarrArrayReadTest {
    private static final int[] SHAPE = {5, 6, 7}, CHUNKS = {2, 4, 3};
    private static final ZarrFixture.Field FIELD = (x, y, z) -> 37.25 * x - 11 * y + 300 * z + 0.5;
    private static final String MISSING = "1.0.2";

    @TempDir
    Path dir;

    static Stream<Arguments> dtypesAndCodecs() {
        Object[][] dtypes = {
            {"|u1", VoxelType.UINT8},
            {"|i1", VoxelType.INT8},
            {"<u2", VoxelType.UINT16},
            {">u2", VoxelType.UINT16},
            {"<i2", VoxelType.INT16},
            {">i2", VoxelType.INT16},
            {"<u4", VoxelType.UINT32},
            {">i4", VoxelType.INT32},
            {"<f4", VoxelType.FLOAT32},
            {">f4", VoxelType.FLOAT32},
            {"<f8", VoxelType.FLOAT64},
            {">f8", VoxelType.FLOAT64}
        };
        String[] codecs = {"null", "{\"id\":\"zlib\",\"level\":1}", "{\"id\":\"gzip\",\"level\":5}"};
        return Stream.of(dtypes).flatMap(d -> Stream.of(codecs).map(c -> Arguments.of(d[0], d[1], c)));
    }

    @ParameterizedTest(name = "{0} {2}")
    @MethodSource("dtypesAndCodecs")
    void everyVoxelReadsAsWrittenAndAMissingChunkAsTheFill(String dtype, VoxelType type, String codec) {
        ZarrFixture.write(dir, dtype, type, codec, SHAPE, CHUNKS, 7, FIELD, MISSING);
        Volume v = Volumes.read(dir);
        assertEquals(type, v.type());
        assertEquals(SHAPE[2], v.nx());
        assertEquals(SHAPE[1], v.ny());
        assertEquals(SHAPE[0], v.nz());
        int filled = 0;
        for (int z = 0; z < SHAPE[0]; z++) {
            for (int y = 0; y < SHAPE[1]; y++) {
                for (int x = 0; x < SHAPE[2]; x++) {
                    boolean missing = z / CHUNKS[0] == 1 && y / CHUNKS[1] == 0 && x / CHUNKS[2] == 2;
                    double expected = missing ? 7 : ZarrFixture.stored(type, FIELD, x, y, z);
                    if (missing) filled++;
                    assertEquals(expected, v.stored(v.index(x, y, z)), 0, "voxel " + x + "," + y + "," + z);
                }
            }
        }
        assertEquals(2 * 4 * 1, filled); // chunk (1, 0, 2) holds x = 6 only, the array being 7 wide
    }

    @Test
    void aChunkReadsWholeAndLittleEndianAlsoAsynchronously() throws Exception {
        ZarrFixture.write(dir, ">i2", VoxelType.INT16, "{\"id\":\"zlib\"}", SHAPE, CHUNKS, -5, FIELD, MISSING);
        ZarrArray array = OmeZarr.open(new LocalStore(dir)).level(0).array();
        assertEquals(3, array.metadata().chunksZ());
        assertEquals(2, array.metadata().chunksY());
        assertEquals(3, array.metadata().chunksX());
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            ByteBuffer far = array.readChunkAsync(2, 1, 2, pool).get(10, TimeUnit.SECONDS);
            assertEquals(CHUNKS[0] * CHUNKS[1] * CHUNKS[2] * 2, far.capacity());
            // padding beyond the array is stored too: chunk voxel (0, 0, 0) is array voxel (6, 4, 4)
            assertEquals(ZarrFixture.stored(VoxelType.INT16, FIELD, 6, 4, 4), far.getShort(0));
            assertEquals(
                    ZarrFixture.stored(VoxelType.INT16, FIELD, 8, 7, 5), far.getShort(2 * (3 * 4 * 1 + 3 * 3 + 2)));
            ByteBuffer missing = array.readChunkAsync(1, 0, 2, pool).get(10, TimeUnit.SECONDS);
            for (int at = 0; at < missing.capacity(); at += 2) assertEquals(-5, missing.getShort(at));
        } finally {
            pool.shutdownNow();
        }
        assertThrows(IndexOutOfBoundsException.class, () -> array.readChunk(3, 0, 0));
    }

    @Test
    void fiveAxesWithSlashSeparatorsRead() {
        ZarrFixture.text(
                dir.resolve(".zarray"),
                "{\"zarr_format\":2,\"shape\":[1,1,2,2,2],\"chunks\":[1,1,1,2,2],"
                        + "\"dtype\":\"|u1\",\"compressor\":null,\"fill_value\":9,\"order\":\"C\",\"filters\":null,"
                        + "\"dimension_separator\":\"/\"}");
        ZarrFixture.text(dir.resolve("0/0/1/0/0"), "abcd");
        Volume v = Volumes.read(dir);
        assertEquals(9, v.stored(v.index(1, 1, 0)));
        assertEquals('d', v.stored(v.index(1, 1, 1)));
        assertEquals('a', v.stored(v.index(0, 0, 1)));
    }

    @Test
    void aChunkThatDecodesShortOrLongIsRefusedNamingIt() throws Exception {
        ZarrFixture.write(dir, "<u2", VoxelType.UINT16, "{\"id\":\"zlib\"}", SHAPE, CHUNKS, 0, FIELD);
        java.nio.file.Files.write(dir.resolve("0.0.0"), ZarrFixture.encode("zlib", new byte[2 * 4 * 3 * 2 - 2]));
        VolumeException shortChunk = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(
                shortChunk.getMessage().contains("chunk '0.0.0' decodes to 46 bytes, the chunk needs 48"),
                shortChunk.getMessage());
        java.nio.file.Files.write(dir.resolve("0.0.0"), ZarrFixture.encode("zlib", new byte[1 << 20]));
        VolumeException bomb = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(bomb.getMessage().contains("decodes to more than the chunk's 48 bytes"), bomb.getMessage());
    }

    @Test
    void aNaNFillFailsNamingTheOptionAndReadsAsTheReplacementWithIt() {
        ZarrFixture.write(dir, "<f4", VoxelType.FLOAT32, "null", SHAPE, CHUNKS, Double.NaN, FIELD, MISSING);
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(
                e.getMessage().contains("voxel (6, 0, 2) is NaN")
                        && e.getMessage().contains("--replace-nan VALUE"),
                e.getMessage());
        Volume v = Volumes.read(dir, ReadOptions.builder().replaceNonFinite(-1).build());
        assertEquals(-1, v.stored(v.index(6, 3, 3)));
        assertEquals(ZarrFixture.stored(VoxelType.FLOAT32, FIELD, 5, 3, 3), v.stored(v.index(5, 3, 3)));
    }

    @Test
    void aLevelTooLargeForOneVolumeIsRefusedNamingTheOption() {
        ZarrFixture.text(
                dir.resolve(".zarray"),
                "{\"zarr_format\":2,\"shape\":[2048,2048,1024],\"chunks\":[64,64,64],"
                        + "\"dtype\":\"<u2\",\"compressor\":null,\"fill_value\":0,\"order\":\"C\",\"filters\":null}");
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(
                e.getMessage().contains("more than the 2 GiB one volume holds")
                        && e.getMessage().contains("--level N"),
                e.getMessage());
        VolumeException level = assertThrows(
                VolumeException.class,
                () -> Volumes.read(dir, ReadOptions.builder().level(1).build()));
        assertTrue(level.getMessage().contains("has levels 0 to 0, not 1 (--level N)"), level.getMessage());
    }
}
