package tiger.volume.io;

import static java.nio.ByteOrder.BIG_ENDIAN;
import static java.nio.ByteOrder.LITTLE_ENDIAN;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.volume.io.SharedDatasets.after;
import static tiger.volume.io.SharedDatasets.bytes;
import static tiger.volume.io.SharedDatasets.folder;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Base64;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;
import org.junit.jupiter.api.Test;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * One test per dataset of {@code ../shared/datasets}: dims, spacing, type and value range as its README states
 * them, and voxels of one slice against the file's bytes read here with plain java.nio at their known offsets. The
 * engine and the small volumes are read from the copies {@code datasets/} bundles ({@link BundledDatasets}), so
 * they run in a bare clone; the others skip without {@code ../shared}.
 */
class SharedDatasetsReadTest {
    /** The value the file holds at voxel (i, j) of the slice under test. */
    private interface FileVoxel {
        double at(int i, int j);
    }

    @Test
    void cthead() throws Exception {
        Path slices = folder("cthead").resolve("slices");
        Volume v = Volumes.read(
                slices.resolve("CThead.%d"),
                ReadOptions.builder()
                        .raw(256, 256, 0, VoxelType.UINT16, BIG_ENDIAN, 1, 1, 2)
                        .slices(1, 113)
                        .build());
        assertVolume(v, 256, 256, 113, VoxelType.UINT16, 1, 1, 2, 0, 3272);
        ByteBuffer file = bytes(slices.resolve("CThead.57"), BIG_ENDIAN);
        assertSlice(v, 56, (i, j) -> file.getShort(2 * (i + 256 * j)) & 0xFFFF);
    }

    @Test
    void engine() throws Exception {
        Path raw = BundledDatasets.ENGINE;
        Volume v = Volumes.read(
                raw,
                ReadOptions.builder()
                        .raw(256, 256, 128, VoxelType.UINT8, LITTLE_ENDIAN, 1, 1, 1)
                        .build());
        assertVolume(v, 256, 256, 128, VoxelType.UINT8, 1, 1, 1, 0, 255);
        ByteBuffer file = bytes(raw, LITTLE_ENDIAN);
        assertSlice(v, 64, (i, j) -> file.get(i + 256 * (j + 256 * 64)) & 0xFF);
    }

    /** The one test that reads the 189 MB bunny; it also prints the load time. */
    @Test
    void bunnyCt() throws Exception {
        Path slices = folder("bunny_ct").resolve("slices");
        long start = System.nanoTime();
        Volume v = Volumes.read(
                slices.resolve("%03d.raw.gz"),
                ReadOptions.builder()
                        .raw(512, 512, 0, VoxelType.INT16, BIG_ENDIAN, 0.337891, 0.337891, 0.5)
                        .slices(1, 361)
                        .build());
        System.out.printf("bunny_ct: %s read in %.2f s%n", v, (System.nanoTime() - start) / 1e9);
        assertVolume(v, 512, 512, 361, VoxelType.INT16, 0.337891, 0.337891, 0.5, -2000, 4095);
        ByteBuffer file = bytes(slices.resolve("181.raw.gz"), BIG_ENDIAN);
        assertSlice(v, 180, (i, j) -> file.getShort(2 * (i + 512 * j)));
    }

    @Test
    void vhfHeadCt() throws Exception {
        Path dicom = folder("vhf_head_ct").resolve("dicom");
        Volume v = Volumes.read(dicom);
        assertVolume(v, 512, 512, 117, VoxelType.INT16, 1, 1, 2, -1024, 3063);
        assertEquals(-1024, v.intercept());
        // pixel data at byte 1342 of every file (explicit VR little endian); slices ordered by z = 1500, 1502, ...
        for (int k : new int[] {0, 58, 116}) {
            ByteBuffer file = bytes(dicom.resolve("vhf." + (1501 + 2 * k) + ".dcm"), LITTLE_ENDIAN);
            assertSlice(v, k, (i, j) -> file.getShort(1342 + 2 * (i + 512 * j)) - 1024);
        }
    }

    @Test
    void tciaDicomStack() throws Exception {
        Path dicom = folder("tcia_dicom_stack").resolve("dicom");
        Volume v = Volumes.read(dicom);
        assertVolume(v, 512, 512, 3, VoxelType.UINT16, 0.9765625, 0.9765625, 12, 0, 346);
        // positions z = 12, 0, -12 for files 1-1, 1-2, 1-3: ascending z puts 1-3 first; pixel data at byte 3608
        for (int k = 0; k < 3; k++) {
            ByteBuffer file = bytes(dicom.resolve("1-" + (3 - k) + ".dcm"), LITTLE_ENDIAN);
            assertSlice(v, k, (i, j) -> file.getShort(3608 + 2 * (i + 512 * j)) & 0xFFFF);
        }
    }

    @Test
    void headsq() throws Exception {
        Path folder = BundledDatasets.folder("headsq");
        Volume v = Volumes.read(folder.resolve("quarter.nhdr"));
        assertVolume(v, 64, 64, 93, VoxelType.INT16, 3.2, 3.2, 1.5, 0, 3926);
        ByteBuffer file = bytes(folder.resolve("quarter.47"), LITTLE_ENDIAN);
        assertSlice(v, 46, (i, j) -> file.getShort(2 * (i + 64 * j)));
    }

    @Test
    void headmr() throws Exception {
        Path folder = BundledDatasets.folder("headmr");
        Volume v = Volumes.read(folder.resolve("HeadMRVolume.mhd"));
        assertVolume(v, 48, 62, 42, VoxelType.UINT8, 4, 4, 4, 0, 255);
        ByteBuffer file = bytes(folder.resolve("HeadMRVolume.raw"), LITTLE_ENDIAN);
        assertSlice(v, 21, (i, j) -> file.get(i + 48 * (j + 62 * 21)) & 0xFF);
    }

    @Test
    void avg152T1() throws Exception {
        Path nii = BundledDatasets.folder("avg152T1").resolve("avg152T1_RL_nifti.nii.gz");
        Volume v = Volumes.read(nii);
        assertVolume(v, 91, 109, 91, VoxelType.UINT8, 2, 2, 2, 0, 255);
        ByteBuffer file = bytes(nii, BIG_ENDIAN);
        assertEquals(352, (int) file.getFloat(108), "vox_offset of this big-endian header");
        assertSlice(v, 45, (i, j) -> file.get(352 + i + 91 * (j + 109 * 45)) & 0xFF);
    }

    @Test
    void hydrogen() throws Exception {
        Path vti = BundledDatasets.folder("hydrogen").resolve("hydrogen.vti");
        Volume v = Volumes.read(vti);
        assertVolume(v, 64, 64, 64, VoxelType.FLOAT32, 1, 1, 1, 0, 1);
        ByteBuffer values = inflateInlineVtkArray(vti);
        assertSlice(v, 32, (i, j) -> values.getFloat(4 * (i + 64 * (j + 64 * 32))));
    }

    @Test
    void ironprot() throws Exception {
        Path vtk = BundledDatasets.folder("ironprot").resolve("ironProt.vtk");
        Volume v = Volumes.read(vtk);
        assertVolume(v, 68, 68, 68, VoxelType.UINT8, 1, 1, 1, 0, 255);
        ByteBuffer file = bytes(vtk, BIG_ENDIAN);
        int data = after(file, "LOOKUP_TABLE default\n");
        assertSlice(v, 34, (i, j) -> file.get(data + i + 68 * (j + 68 * 34)) & 0xFF);
    }

    @Test
    void carotid() throws Exception {
        Path vtk = folder("carotid").resolve("carotid.vtk");
        Volume v = Volumes.read(vtk);
        assertVolume(v, 76, 49, 45, VoxelType.FLOAT32, 1, 1, 1, 0, 580);
        ByteBuffer file = bytes(vtk, BIG_ENDIAN);
        int data = after(file, "LOOKUP_TABLE default\n");
        assertSlice(v, 22, (i, j) -> file.getFloat(data + 4 * (i + 76 * (j + 49 * 22))));
    }

    @Test
    void neghip() throws Exception {
        Path slc = BundledDatasets.folder("neghip").resolve("neghip.slc");
        Volume v = Volumes.read(slc);
        assertVolume(v, 66, 66, 66, VoxelType.UINT8, 1, 1, 1, 0, 255);
        byte[] slice = decodeSlcSlice(slc, 33, 66 * 66);
        assertSlice(v, 33, (i, j) -> slice[i + 66 * j] & 0xFF);
    }

    @Test
    void embryo() throws Exception {
        Path slc = folder("embryo").resolve("embryo.slc");
        Volume v = Volumes.read(slc);
        // the README gives the type's range 0..255; the voxels peak at 197 (also by the decoder below, over all slices)
        assertVolume(v, 256, 256, 256, VoxelType.UINT8, 1, 1, 1, 0, 197);
        byte[] slice = decodeSlcSlice(slc, 128, 256 * 256);
        assertSlice(v, 128, (i, j) -> slice[i + 256 * j] & 0xFF);
        assertEquals(0, v.value(255, 255, 128), "the byte each slice lacks reads as 0");
    }

    @Test
    void lidc2() throws Exception {
        Path folder = folder("lidc2").resolve("LIDC2.vti");
        Volume v = Volumes.read(folder);
        assertVolume(v, 256, 256, 133, VoxelType.UINT8, 1.40625, 1.40625, 2.5, 0, 255);
        ByteBuffer file = bytes(folder.resolve("data/b1ad142a1ebc80f957fcdc329e876d51.gz"), LITTLE_ENDIAN);
        assertSlice(v, 66, (i, j) -> file.get(i + 256 * (j + 256 * 66)) & 0xFF);
    }

    private static void assertVolume(
            Volume v, int nx, int ny, int nz, VoxelType type, double sx, double sy, double sz, double min, double max) {
        assertEquals(nx + "x" + ny + "x" + nz + " " + type, v.nx() + "x" + v.ny() + "x" + v.nz() + " " + v.type());
        assertEquals(sx, v.sx(), 1e-6);
        assertEquals(sy, v.sy(), 1e-6);
        assertEquals(sz, v.sz(), 1e-6);
        assertEquals(min, v.min(), 1e-6, "min");
        assertEquals(max, v.max(), 1e-3, "max");
    }

    /** Compares slice k at a spread of points, some of which must hold more than background. */
    private static void assertSlice(Volume v, int k, FileVoxel file) {
        boolean content = false;
        for (int[] p : new int[][] {
            {v.nx() / 2, v.ny() / 2},
            {v.nx() / 3, v.ny() / 2},
            {v.nx() / 2, 2 * v.ny() / 3},
            {2 * v.nx() / 3, v.ny() / 3},
            {v.nx() / 4, v.ny() / 4},
            {v.nx() - 1, v.ny() - 1},
            {1, 0}
        }) {
            double expected = file.at(p[0], p[1]);
            assertEquals(expected, v.value(p[0], p[1], k), 1e-6, "voxel (" + p[0] + ", " + p[1] + ", " + k + ")");
            content |= expected != file.at(0, 0);
        }
        assertTrue(content, "slice " + k + " shows only background at the points checked");
    }

    /** The inline, zlib-compressed, base64 array of a .vti written by VTK: header unit, then the blocks. */
    private static ByteBuffer inflateInlineVtkArray(Path vti) throws IOException, DataFormatException {
        String xml = Files.readString(vti, StandardCharsets.ISO_8859_1);
        int start = xml.indexOf('>', xml.indexOf("<DataArray")) + 1;
        String text = xml.substring(start, xml.indexOf('<', start)).replaceAll("\\s", "");
        ByteBuffer table = ByteBuffer.wrap(Base64.getDecoder().decode(text.substring(0, 16)))
                .order(LITTLE_ENDIAN);
        int blocks = table.getInt(0);
        int sizeChars = (4 * blocks + 2) / 3 * 4;
        ByteBuffer sizes = ByteBuffer.wrap(Base64.getDecoder().decode(text.substring(16, 16 + sizeChars)))
                .order(LITTLE_ENDIAN);
        byte[] packed = Base64.getDecoder().decode(text.substring(16 + sizeChars));
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (int b = 0, at = 0; b < blocks; at += sizes.getInt(4 * b), b++) {
            Inflater inflater = new Inflater();
            inflater.setInput(packed, at, sizes.getInt(4 * b));
            byte[] block = new byte[table.getInt(4)];
            out.write(block, 0, inflater.inflate(block));
            inflater.end();
        }
        return ByteBuffer.wrap(out.toByteArray()).order(LITTLE_ENDIAN);
    }

    /** Slice k of an SLC file, decoded here: four header lines, "w h X" and a 3·w·h icon, then "size X" and runs. */
    private static byte[] decodeSlcSlice(Path slc, int k, int voxels) throws IOException {
        ByteBuffer file = bytes(slc, LITTLE_ENDIAN);
        int at = after(file, "X") + 3 * 100 * 100;
        for (int slice = 0; ; slice++) {
            int x = at;
            while (file.get(x) != 'X') x++;
            int size = Integer.parseInt(new String(file.array(), at, x - at, StandardCharsets.ISO_8859_1).trim());
            at = x + 1;
            if (slice < k) {
                at += size;
                continue;
            }
            byte[] out = new byte[voxels];
            for (int o = 0, end = at + size; at < end; ) {
                int control = file.get(at++) & 0xFF, count = control & 0x7F;
                if (count == 0) break;
                for (int n = 0; n < count; n++) out[o++] = (control & 0x80) != 0 ? file.get(at++) : file.get(at);
                if ((control & 0x80) == 0) at++;
            }
            return out;
        }
    }
}
