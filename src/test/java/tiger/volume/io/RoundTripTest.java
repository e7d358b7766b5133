package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.MethodSource;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * Volumes written by the test writers in every format, with every voxel type and byte order the format has and odd
 * dims, read back exact: dims, spacing, type, rescale and every stored byte.
 */
class RoundTripTest {
    private static final int NX = 37, NY = 23, NZ = 11;

    @TempDir
    Path dir;

    static Stream<Arguments> typesAndOrders() {
        return Arrays.stream(VoxelType.values())
                .flatMap(t ->
                        Stream.of(Arguments.of(t, ByteOrder.LITTLE_ENDIAN), Arguments.of(t, ByteOrder.BIG_ENDIAN)));
    }

    static Stream<Arguments> integerTypesAndSyntaxes() {
        return Arrays.stream(VoxelType.values())
                .filter(VoxelType::isInteger)
                .flatMap(t -> Arrays.stream(DicomWriter.Syntax.values()).map(s -> Arguments.of(t, s)));
    }

    @ParameterizedTest
    @MethodSource("typesAndOrders")
    void raw(VoxelType type, ByteOrder order) throws Exception {
        Volume v = volume(type);
        for (boolean gzip : new boolean[] {false, true}) {
            Path file = dir.resolve("v" + gzip + ".raw");
            FormatWriters.raw(v, file, order, gzip);
            assertSame(v, Volumes.read(file, rawOptions(v, order, NZ).build()), false);
        }
        assertSame(
                v,
                Volumes.read(dir.resolve("vfalse.raw"), rawOptions(v, order, 0).build()),
                false);
    }

    @ParameterizedTest
    @MethodSource("typesAndOrders")
    void rawSlices(VoxelType type, ByteOrder order) throws Exception {
        Volume v = volume(type);
        FormatWriters.rawSlices(v, dir, "s%03d.raw.gz", 5, order, true);
        assertSame(
                v,
                Volumes.read(
                        dir.resolve("s%03d.raw.gz"),
                        rawOptions(v, order, 0).slices(5, 5 + NZ - 1).build()),
                false);
    }

    @ParameterizedTest
    @EnumSource(
            value = VoxelType.class,
            names = {"UINT8", "UINT16"})
    void imageSlices(VoxelType type) throws Exception {
        Volume v = volume(type);
        for (String format : new String[] {"png", "tiff"}) {
            FormatWriters.imageSlices(v, dir, "img%d." + format, 0, format);
            ReadOptions options = ReadOptions.builder()
                    .slices(0, NZ - 1)
                    .raw(NX, NY, 0, type, ByteOrder.LITTLE_ENDIAN, v.sx(), v.sy(), v.sz())
                    .build();
            assertSame(v, Volumes.read(dir.resolve("img%d." + format), options), false);
        }
    }

    @ParameterizedTest
    @MethodSource("typesAndOrders")
    void nrrd(VoxelType type, ByteOrder order) throws Exception {
        Volume v = volume(type);
        for (FormatWriters.NrrdData data : FormatWriters.NrrdData.values()) {
            for (boolean gzip : new boolean[] {false, true}) {
                Path header =
                        dir.resolve(data + "-" + gzip + (data == FormatWriters.NrrdData.ATTACHED ? ".nrrd" : ".nhdr"));
                FormatWriters.nrrd(v, header, order, gzip, data);
                assertSame(v, Volumes.read(header), false);
            }
        }
    }

    @ParameterizedTest
    @MethodSource("typesAndOrders")
    void metaImage(VoxelType type, ByteOrder order) throws Exception {
        Volume v = volume(type);
        for (boolean local : new boolean[] {false, true}) {
            for (boolean compressed : new boolean[] {false, true}) {
                Path header = dir.resolve("v" + compressed + (local ? ".mha" : ".mhd"));
                FormatWriters.metaImage(v, header, order, compressed, local);
                assertSame(v, Volumes.read(header), false);
            }
        }
    }

    @ParameterizedTest
    @MethodSource("typesAndOrders")
    void nifti(VoxelType type, ByteOrder order) throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, type, 0.5, -20);
        for (boolean gzip : new boolean[] {false, true}) {
            Path file = dir.resolve(gzip ? "v.nii.gz" : "v.nii");
            FormatWriters.nifti(v, file, order, gzip);
            assertSame(v, Volumes.read(file), true);
        }
        FormatWriters.niftiPair(v, dir.resolve("pair.hdr"), order);
        assertSame(v, Volumes.read(dir.resolve("pair.hdr")), true);
    }

    @ParameterizedTest
    @MethodSource("integerTypesAndSyntaxes")
    void dicom(VoxelType type, DicomWriter.Syntax syntax) throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, type, 2, -1024);
        DicomWriter.series(v, dir, syntax);
        assertSame(v, Volumes.read(dir), true);
        assertSame(v, Volumes.read(dir.resolve("slice3.dcm")), true);
    }

    @ParameterizedTest
    @MethodSource("typesAndOrders")
    void vti(VoxelType type, ByteOrder order) throws Exception {
        Volume v = volume(type);
        for (FormatWriters.VtiData data : FormatWriters.VtiData.values()) {
            for (boolean zlib : new boolean[] {false, true}) {
                for (boolean wideHeader : new boolean[] {false, true}) {
                    Path file = dir.resolve(data + "-" + zlib + "-" + wideHeader + ".vti");
                    FormatWriters.vti(v, file, order, data, zlib, wideHeader);
                    assertSame(v, Volumes.read(file), false);
                }
            }
        }
    }

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void legacyVtk(VoxelType type) throws Exception {
        Volume v = volume(type);
        for (boolean vectorsFirst : new boolean[] {false, true}) {
            for (boolean cellDataFirst : new boolean[] {false, true}) {
                Path file = dir.resolve("v" + vectorsFirst + cellDataFirst + ".vtk");
                FormatWriters.legacyVtk(v, file, vectorsFirst, cellDataFirst);
                assertSame(v, Volumes.read(file), false);
            }
        }
    }

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void vtkJs(VoxelType type) throws Exception {
        Volume v = volume(type);
        FormatWriters.vtkJs(v, dir.resolve("v.vti"));
        assertSame(v, Volumes.read(dir.resolve("v.vti")), false);
    }

    @Test
    void slc() throws Exception {
        Volume v = volume(VoxelType.UINT8);
        FormatWriters.slc(v, dir.resolve("v.slc"));
        assertSame(v, Volumes.read(dir.resolve("v.slc")), false);
    }

    @Test
    void volvisDat() throws Exception {
        Volume v = TestVolumes.random(NX, NY, NZ, VoxelType.UINT16, 1, 0);
        FormatWriters.volvisDat(v, dir.resolve("v.dat"));
        Volume read = Volumes.read(dir.resolve("v.dat"));
        assertEquals(1, read.sx());
        assertEquals(v.data(), read.data());
    }

    private static Volume volume(VoxelType type) {
        return TestVolumes.random(NX, NY, NZ, type, 1, 0);
    }

    private static ReadOptions.Builder rawOptions(Volume v, ByteOrder order, int nz) {
        return ReadOptions.builder().raw(v.nx(), v.ny(), nz, v.type(), order, v.sx(), v.sy(), v.sz());
    }

    /** Same dims, type, spacing (to float precision where the format stores floats) and stored bytes. */
    private static void assertSame(Volume expected, Volume actual, boolean checkRescale) {
        assertEquals(
                expected.nx() + "x" + expected.ny() + "x" + expected.nz() + " " + expected.type(),
                actual.nx() + "x" + actual.ny() + "x" + actual.nz() + " " + actual.type());
        assertEquals(expected.sx(), actual.sx(), 1e-6);
        assertEquals(expected.sy(), actual.sy(), 1e-6);
        assertEquals(expected.sz(), actual.sz(), 1e-6);
        if (checkRescale) {
            assertEquals(expected.slope(), actual.slope(), 1e-9);
            assertEquals(expected.intercept(), actual.intercept(), 1e-9);
        }
        assertEquals(expected.data(), actual.data(), "stored bytes");
        assertEquals(expected.min(), actual.min(), 1e-9);
        assertEquals(expected.max(), actual.max(), 1e-9);
    }
}
