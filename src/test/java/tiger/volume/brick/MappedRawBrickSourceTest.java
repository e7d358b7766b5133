package tiger.volume.brick;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.RawExtent;
import tiger.volume.io.ReadOptions;

/**
 * Boxes read through memory maps equal the voxels of the volume in memory, exactly (bytes compared): for every
 * voxel type in both byte orders, from a raw file, an attached NRRD and a detached one, over odd dims, with boxes
 * inside, across and beyond the faces (clamp to edge), and with windows of a few rows so that boxes cross them. A
 * file shorter than its header, or a header whose dims no file could hold, is refused naming the file before
 * anything is mapped or allocated.
 */
class MappedRawBrickSourceTest {
    private static final int NX = 13, NY = 7, NZ = 5;

    /** Boxes of the 13×7×5 grid: inside, the whole grid with a one-voxel apron, a corner far outside, a brick. */
    private static final int[][][] BOXES = {
        {{2, 1, 1}, {9, 4, 3}},
        {{-1, -1, -1}, {NX + 2, NY + 2, NZ + 2}},
        {{-5, 6, 4}, {3, 4, 5}},
        {{11, -3, 2}, {6, 1, 1}},
        {{0, 0, 0}, {1, 1, 1}}
    };

    @TempDir
    Path dir;

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void rawFilesInEitherByteOrderReadAsTheVolume(VoxelType type) throws IOException {
        Volume v = TestVolumes.random(NX, NY, NZ, type, 1, 0);
        for (ByteOrder order : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
            Path file = dir.resolve(type + "-" + order + ".raw");
            Files.write(file, TestVolumes.storedBytes(v, order));
            ReadOptions raw =
                    ReadOptions.builder().raw(NX, NY, NZ, type, order, 1, 1, 1).build();
            assertBoxesEqual(v, MappedRawBrickSource.open(file, raw), type + " " + order);
            // nz = 0: the slice count from the file's size
            ReadOptions sized =
                    ReadOptions.builder().raw(NX, NY, 0, type, order, 1, 1, 1).build();
            assertEquals(NZ, RawExtent.of(file, sized).nz());
        }
    }

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void windowsOfAFewRowsAreCrossedSeamlessly(VoxelType type) throws IOException {
        Volume v = TestVolumes.random(NX, NY, NZ, type, 1, 0);
        Path file = dir.resolve("w.raw");
        Files.write(file, TestVolumes.storedBytes(v, ByteOrder.BIG_ENDIAN));
        RawExtent extent = RawExtent.of(
                file,
                ReadOptions.builder()
                        .raw(NX, NY, NZ, type, ByteOrder.BIG_ENDIAN, 1, 1, 1)
                        .build());
        // 3 rows a window: 12 windows, each boundary inside some box of BOXES
        assertBoxesEqual(v, new MappedRawBrickSource(extent, 3L * NX * type.bytes()), type + " in 3-row windows");
    }

    @Test
    void attachedAndDetachedNrrdsWithByteSkipReadAsTheVolume() throws IOException {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 1, 0);
        byte[] big = TestVolumes.storedBytes(v, ByteOrder.BIG_ENDIAN);
        String fields = "type: short\ndimension: 3\nsizes: " + NX + " " + NY + " " + NZ
                + "\nendian: big\nencoding: raw\nspacings: 0.5 0.75 1.25\n";
        Path attached = dir.resolve("a.nrrd");
        byte[] header = ("NRRD0004\n" + fields + "\n").getBytes(StandardCharsets.US_ASCII);
        Files.write(attached, concat(header, big));
        MappedRawBrickSource a = MappedRawBrickSource.open(attached, ReadOptions.defaults());
        assertEquals(header.length, a.extent().offset());
        assertEquals(1.25, a.extent().sz());
        assertBoxesEqual(v, a, "attached");

        Path data = dir.resolve("d.raw");
        Files.write(data, concat(new byte[7], big));
        Path detached = dir.resolve("d.nhdr");
        Files.writeString(detached, "NRRD0004\n" + fields + "byte skip: 7\ndata file: d.raw\n");
        MappedRawBrickSource d = MappedRawBrickSource.open(detached, ReadOptions.defaults());
        assertEquals(data.toRealPath(), d.extent().file().toRealPath());
        assertEquals(7, d.extent().offset());
        assertBoxesEqual(v, d, "detached");
    }

    @Test
    void aTruncatedFileIsRefusedNamingItAndBothLengths() throws IOException {
        Path file = dir.resolve("short.raw");
        Files.write(file, new byte[NX * NY * NZ * 2 - 1]);
        ReadOptions raw = ReadOptions.builder()
                .raw(NX, NY, NZ, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                .build();
        VolumeException e = assertThrows(VolumeException.class, () -> MappedRawBrickSource.open(file, raw));
        assertTrue(
                e.getMessage().startsWith(file + ": holds 909 bytes, but 13x7x5 uint16 voxels from byte 0 need 910"),
                e.getMessage());
    }

    @Test
    void aHeaderThatLiesAboutDimsIsRefusedBeforeMapping() throws IOException {
        // 64 GiB promised by 16 bytes: refused by the length check, with nothing mapped or allocated
        Path lying = dir.resolve("lying.nrrd");
        Files.writeString(
                lying,
                "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 4096 4096 2048\nendian: little\nencoding: raw\n\n"
                        + "0123456789abcdef");
        VolumeException e =
                assertThrows(VolumeException.class, () -> MappedRawBrickSource.open(lying, ReadOptions.defaults()));
        assertTrue(
                e.getMessage()
                        .contains(
                                "holds 103 bytes, but 4096x4096x2048 uint16 voxels from byte 87 need 68719476823; the file is truncated"),
                e.getMessage());
        // sizes past what any axis may hold, and a compressed encoding, are refused reading the header
        Path huge = dir.resolve("huge.nrrd");
        Files.writeString(huge, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3000000000 1 1\nencoding: raw\n\nx");
        e = assertThrows(VolumeException.class, () -> MappedRawBrickSource.open(huge, ReadOptions.defaults()));
        assertTrue(e.getMessage().startsWith(huge + ": dims 3000000000x1x1 must each lie in"), e.getMessage());
        Path gzip = dir.resolve("gz.nrrd");
        Files.writeString(gzip, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: gzip\n\nx");
        e = assertThrows(VolumeException.class, () -> MappedRawBrickSource.open(gzip, ReadOptions.defaults()));
        assertTrue(e.getMessage().contains("a memory-mapped read needs raw encoding"), e.getMessage());
    }

    private static void assertBoxesEqual(Volume v, BrickSource source, String what) {
        assertArrayEquals(new int[] {NX, NY, NZ}, source.dimensions(0));
        assertEquals(v.type(), source.type());
        for (int[][] box : BOXES) {
            assertArrayEquals(
                    Boxes.clamped(v, box[0], box[1]),
                    Boxes.read(source, 0, box[0], box[1]),
                    what + " box " + Arrays.deepToString(box));
        }
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] out = Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }
}
