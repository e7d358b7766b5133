package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CancellationException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Bad input of every kind the readers promise to report: each case is a VolumeException whose message names the
 * file at fault and what is wrong with it. Headers that claim more than their files hold fail before anything is
 * allocated, which the cases with claims of a gigabyte and more check by failing at once.
 */
class BadInputTest {
    private static final int NX = 37, NY = 23, NZ = 11;

    @TempDir
    Path dir;

    @Test
    void truncatedRawFile() throws Exception {
        Path file = dir.resolve("short.raw");
        Files.write(file, new byte[NX * NY * NZ * 2 - 1]);
        assertFails(
                file,
                raw(VoxelType.INT16, NZ),
                file,
                "holds 18721 bytes of voxels, less than the 18722 bytes of 37x23x11 int16");
    }

    @Test
    void rawFileLongerThanItsDims() throws Exception {
        Path file = dir.resolve("long.raw");
        Files.write(file, new byte[NX * NY * NZ + 1]);
        assertFails(file, raw(VoxelType.UINT8, NZ), file, "holds more than the 9361 bytes of 37x23x11 uint8");
    }

    @Test
    void rawFileOfNoWholeSliceCount() throws Exception {
        Path file = dir.resolve("odd.raw");
        Files.write(file, new byte[NX * NY + 5]);
        assertFails(file, raw(VoxelType.UINT8, 0), file, "not a whole number of 37x23 uint8 slices");
    }

    @Test
    void truncatedGzipStream() throws Exception {
        Path file = dir.resolve("cut.raw.gz");
        byte[] gzip = FormatWriters.gzip(TestVolumes.storedBytes(volume(VoxelType.INT16), ByteOrder.LITTLE_ENDIAN));
        Files.write(file, Arrays.copyOf(gzip, gzip.length / 2));
        assertFails(file, raw(VoxelType.INT16, NZ), file, "data ends after");
    }

    @Test
    void corruptGzipData() throws Exception {
        Path nii = dir.resolve("corrupt.nii.gz");
        FormatWriters.nifti(volume(VoxelType.FLOAT32), nii, ByteOrder.LITTLE_ENDIAN, true);
        byte[] bytes = Files.readAllBytes(nii);
        for (int at = 40; at < bytes.length - 40; at += 7) bytes[at] ^= 0x5A;
        Files.write(nii, bytes);
        assertFails(nii, ReadOptions.defaults(), nii, "corrupt compressed data");
    }

    @Test
    void gzipTooSmallForItsClaimIsRefusedBeforeDecoding() throws Exception {
        Path file = dir.resolve("bomb.raw.gz");
        Files.write(file, FormatWriters.gzip(new byte[100]));
        ReadOptions huge = ReadOptions.builder()
                .raw(1000, 1000, 1000, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                .build();
        assertFails(file, huge, file, "decodes to at most");
    }

    @Test
    void headerThatLiesAboutTheSize() throws Exception {
        Path nrrd = dir.resolve("lies.nrrd");
        Files.write(
                nrrd,
                FormatWriters.concat(
                        "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1000 1000 1000\nencoding: raw\n\n"
                                .getBytes(StandardCharsets.US_ASCII),
                        new byte[1000]));
        assertFails(
                nrrd,
                ReadOptions.defaults(),
                nrrd,
                "holds 1000 bytes of voxels, less than the 1000000000 bytes of 1000x1000x1000 uint8");
    }

    @Test
    void negativeZeroAndOverflowingDims() throws Exception {
        String[][] cases = {
            {"-5 64 64", "dims -5x64x64 must all be positive"},
            {"64 0 64", "dims 64x0x64 must all be positive"},
            {"100000 100000 100000", "exceed the 2 GiB a volume may hold"},
            {"4294967296 4294967296 4294967296", "exceed the 2 GiB"}
        };
        for (String[] c : cases) {
            Path nhdr = dir.resolve("dims.nhdr");
            Files.writeString(
                    nhdr,
                    "NRRD0004\ntype: short\ndimension: 3\nsizes: " + c[0]
                            + "\nendian: little\nencoding: raw\ndata file: dims.raw\n");
            assertFails(nhdr, ReadOptions.defaults(), nhdr, c[1]);
        }
        Path mhd = dir.resolve("zero.mhd");
        Files.writeString(mhd, "NDims = 3\nDimSize = 0 4 4\nElementType = MET_UCHAR\nElementDataFile = zero.raw\n");
        assertFails(mhd, ReadOptions.defaults(), mhd, "must all be positive");
    }

    @Test
    void unknownVoxelTypes() throws Exception {
        Path nrrd = dir.resolve("int64.nhdr");
        Files.writeString(nrrd, "NRRD0004\ntype: int64\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: x.raw\n");
        assertFails(nrrd, ReadOptions.defaults(), nrrd, "type 'int64' is not supported");
        Path mhd = dir.resolve("int64.mhd");
        Files.writeString(mhd, "NDims = 3\nDimSize = 2 2 2\nElementType = MET_LONG_LONG\nElementDataFile = x.raw\n");
        assertFails(mhd, ReadOptions.defaults(), mhd, "ElementType MET_LONG_LONG is not supported");
        Path nii = dir.resolve("int64.nii");
        FormatWriters.nifti(volume(VoxelType.UINT8), nii, ByteOrder.LITTLE_ENDIAN, false);
        patch(
                nii,
                ByteBuffer.allocate(2)
                        .order(ByteOrder.LITTLE_ENDIAN)
                        .putShort((short) 1024)
                        .array(),
                70);
        assertFails(nii, ReadOptions.defaults(), nii, "datatype 1024 is not supported");
        Path vtk = dir.resolve("int64.vtk");
        Files.writeString(
                vtk,
                "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                        + "POINT_DATA 8\nSCALARS s vtktypeint64 1\nLOOKUP_TABLE default\n");
        assertFails(vtk, ReadOptions.defaults(), vtk, "has no supported type");
        Path vti = dir.resolve("int64.vti");
        FormatWriters.vti(
                volume(VoxelType.FLOAT32),
                vti,
                ByteOrder.LITTLE_ENDIAN,
                FormatWriters.VtiData.APPENDED_RAW,
                false,
                false);
        Files.writeString(
                vti,
                Files.readString(vti, StandardCharsets.ISO_8859_1)
                        .replace("type=\"Float32\" Name=\"density\"", "type=\"Int64\" Name=\"density\""),
                StandardCharsets.ISO_8859_1);
        assertFails(vti, ReadOptions.defaults(), vti, "array type Int64 is not supported");
    }

    @Test
    void wrongMagic() throws Exception {
        Path nrrd = dir.resolve("magic.nrrd");
        Files.writeString(nrrd, "NRRX0004\ntype: uint8\n");
        assertFails(nrrd, ReadOptions.defaults(), nrrd, "does not start with the NRRD magic");
        Path nii = dir.resolve("magic.nii");
        FormatWriters.nifti(volume(VoxelType.UINT8), nii, ByteOrder.BIG_ENDIAN, false);
        patch(nii, "n+2".getBytes(StandardCharsets.US_ASCII), 344);
        assertFails(nii, ReadOptions.defaults(), nii, "magic is 'n+2', neither n+1 nor ni1");
        patch(nii, new byte[] {0, 0, 1, 0x5D}, 0);
        assertFails(nii, ReadOptions.defaults(), nii, "sizeof_hdr is");
        Path vtk = dir.resolve("magic.vtk");
        Files.writeString(vtk, "# vtk DataFyle Version 3.0\n");
        assertFails(vtk, ReadOptions.defaults(), vtk, "does not start with '# vtk DataFile'");
        Path slc = dir.resolve("magic.slc");
        Files.writeString(slc, "11112\n2 2 2 8\n");
        assertFails(slc, ReadOptions.defaults(), slc, "does not start with the SLC magic");
        Path vti = dir.resolve("magic.vti");
        Files.writeString(vti, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"></VTKFile>\n");
        assertFails(vti, ReadOptions.defaults(), vti, "is a VTK XML PolyData, not ImageData");
    }

    @Test
    void binaryJunkWhereAHeaderBelongs() throws Exception {
        Path nrrd = dir.resolve("junk.nrrd");
        Files.write(
                nrrd,
                FormatWriters.concat("NRRD0004\ntype: uint8\n".getBytes(StandardCharsets.US_ASCII), new byte[100]));
        assertFails(nrrd, ReadOptions.defaults(), nrrd, "binary data inside the header");
    }

    @Test
    void missingSliceFiles() throws Exception {
        List<Path> slices =
                FormatWriters.rawSlices(volume(VoxelType.UINT8), dir, "s%02d.raw", 1, ByteOrder.LITTLE_ENDIAN, false);
        Files.delete(slices.get(6));
        Path pattern = dir.resolve("s%02d.raw");
        assertFails(pattern, raw(VoxelType.UINT8, 0).slices(1, NZ).build(), slices.get(6), "slice file is missing");
        Path nhdr = dir.resolve("series.nhdr");
        Files.writeString(
                nhdr,
                "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 37 23 11\nencoding: raw\ndata file: s%02d.raw 1 11 1\n");
        assertFails(nhdr, ReadOptions.defaults(), slices.get(6), "file not found");
    }

    @Test
    void sliceFileOfTheWrongSize() throws Exception {
        List<Path> slices =
                FormatWriters.rawSlices(volume(VoxelType.UINT16), dir, "s%d.raw", 0, ByteOrder.BIG_ENDIAN, false);
        Files.write(slices.get(3), new byte[10]);
        ReadOptions options = raw(VoxelType.UINT16, 0).slices(0, NZ - 1).build();
        assertFails(
                dir.resolve("s%d.raw"),
                options,
                slices.get(3),
                "holds 10 bytes of voxels, less than the 1702 bytes per file");
    }

    @Test
    void corruptSliceOfASeriesReadConcurrentlyIsTheOneNamed() throws Exception {
        List<Path> slices =
                FormatWriters.rawSlices(volume(VoxelType.INT16), dir, "s%d.raw.gz", 0, ByteOrder.LITTLE_ENDIAN, true);
        byte[] bytes = Files.readAllBytes(slices.get(7));
        for (int at = 20; at < bytes.length - 10; at += 7) bytes[at] ^= 0x5A;
        Files.write(slices.get(7), bytes);
        assertFails(
                dir.resolve("s%d.raw.gz"),
                raw(VoxelType.INT16, 0).slices(0, NZ - 1),
                slices.get(7),
                "corrupt compressed data");
    }

    @Test
    void sliceSeriesWithoutTheOptionsItNeeds() throws Exception {
        FormatWriters.rawSlices(volume(VoxelType.UINT8), dir, "s%d.raw", 0, ByteOrder.LITTLE_ENDIAN, false);
        Path pattern = dir.resolve("s%d.raw");
        assertFails(
                pattern,
                ReadOptions.defaults(),
                pattern,
                "needs the index range of its files (option --slices FIRST LAST)");
        assertFails(
                pattern,
                ReadOptions.builder().slices(0, NZ - 1).build(),
                pattern,
                "headerless slices need their layout (option --raw NX NY 0 TYPE ENDIAN [SX SY SZ])");
    }

    @Test
    void compressedDicomTransferSyntax() throws Exception {
        DicomWriter.seriesDeclaring(volume(VoxelType.INT16), dir, "1.2.840.10008.1.2.4.90");
        Path first = dir.resolve("slice0.dcm");
        VolumeException e = assertFails(
                dir, ReadOptions.defaults(), first, "1.2.840.10008.1.2.4.90 (JPEG 2000 Lossless) is compressed");
        assertTrue(e.getMessage().contains("decompress"), e.getMessage());
    }

    @Test
    void truncatedDicomFiles() throws Exception {
        DicomWriter.series(volume(VoxelType.INT16), dir, DicomWriter.Syntax.EXPLICIT_LITTLE);
        Path file = dir.resolve("slice4.dcm");
        byte[] bytes = Files.readAllBytes(file);
        Files.write(file, Arrays.copyOf(bytes, bytes.length - 100));
        assertFails(dir, ReadOptions.defaults(), file, "holds 1602 bytes of voxels, less than the 1702 bytes per file");
        Files.write(file, Arrays.copyOf(bytes, 300));
        assertFails(dir, ReadOptions.defaults(), file, "ends inside its DICOM header");
    }

    /**
     * A named file's series reads past broken files of the folder that are not in it: one of another series cut
     * inside its header after its Series Instance UID, one so broken that its series is unknown (named in a
     * warning). The first fails a read of its own series, naming it; the second fails a read of the whole folder.
     */
    @Test
    void brokenSiblingsOfANamedDicomFile() throws Exception {
        Volume v = volume(VoxelType.INT16);
        DicomWriter.series(v, dir, DicomWriter.Syntax.EXPLICIT_LITTLE);
        Path other = Files.createDirectory(dir.resolve("other"));
        DicomWriter.series(v, other, DicomWriter.Syntax.EXPLICIT_LITTLE, data -> data.text(0x0020000E, "UI", "9.9.9"));
        for (int k = 0; k < NZ; k++) Files.move(other.resolve("slice" + k + ".dcm"), dir.resolve("b" + k + ".dcm"));
        Path cut = dir.resolve("b4.dcm");
        byte[] bytes = Files.readAllBytes(cut);
        Files.write(cut, Arrays.copyOf(bytes, bytes.length - NX * NY * 2 - 20)); // inside the rescale elements
        Path junk = dir.resolve("junk.dcm");
        byte[] start = Arrays.copyOf(new byte[128], 144);
        System.arraycopy("DICM".getBytes(StandardCharsets.US_ASCII), 0, start, 128, 4);
        byte[] syntax = {0x02, 0, 0x10, 0, 'U', 'I', 64, 0, '1', '.', '2', '.'}; // a 64-byte UID cut after 4
        System.arraycopy(syntax, 0, start, 132, syntax.length);
        Files.write(junk, start);

        Volume named = Volumes.read(dir.resolve("slice3.dcm"));
        assertEquals(v.data(), named.data(), "the named file's series, whole");
        assertEquals(1, named.warnings().size(), named.warnings().toString());
        assertTrue(
                named.warnings().get(0).contains("junk.dcm"), named.warnings().toString());
        assertFails(dir.resolve("b3.dcm"), ReadOptions.defaults(), cut, "ends inside its DICOM header");
        Path gzip = dir.resolve("slice3.dcm.gz");
        try (var out = new java.util.zip.GZIPOutputStream(Files.newOutputStream(gzip))) {
            out.write(Files.readAllBytes(dir.resolve("slice3.dcm")));
        }
        assertFails(gzip, ReadOptions.defaults(), gzip, "is gzip-compressed; DICOM files are read as stored");
        assertFails(dir, ReadOptions.defaults(), junk, "ends inside its DICOM header");
    }

    /**
     * A series whose one slice differs from the others in what a volume needs the same throughout is refused,
     * naming that slice and what differs: each of DicomSeriesReader's checks, one slice replaced by a file of the
     * same series and position written otherwise (its slope by the volume written, since the writer puts it last).
     */
    @Test
    void dicomSlicesThatDifferFromTheFirst() throws Exception {
        Volume v = volume(VoxelType.INT16);
        DicomWriter.Syntax le = DicomWriter.Syntax.EXPLICIT_LITTLE;
        DicomWriter.series(v, dir, le);
        String[][] cases = {
            {"image size", "rows"},
            {"pixel type", "bits"},
            {"pixel spacing", "spacing"},
            {"rescale slope or intercept", "slope"},
            {"transfer syntax byte order", "order"}
        };
        Path odd = dir.resolve("slice5.dcm");
        byte[] original = Files.readAllBytes(odd);
        for (String[] c : cases) {
            Path other = Files.createDirectories(dir.resolve(c[1]));
            Volume written = c[1].equals("slope") ? TestVolumes.random(NX, NY, NZ, VoxelType.INT16, 3, 0) : v;
            DicomWriter.series(written, other, c[1].equals("order") ? DicomWriter.Syntax.EXPLICIT_BIG : le, data -> {
                switch (c[1]) {
                    case "rows" -> data.us(0x00280010, NY - 1);
                    case "bits" -> data.us(0x00280101, 12);
                    case "spacing" -> data.text(0x00280030, "DS", "2\\2");
                    default -> {}
                }
            });
            Files.copy(other.resolve("slice5.dcm"), odd, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
            assertFails(dir, ReadOptions.defaults(), odd, "differs from slice0.dcm in its " + c[0]);
            Files.write(odd, original);
        }
        assertEquals(v.data(), Volumes.read(dir).data(), "the series as written reads again");
    }

    /** Cell data are values between the grid's points: a file of only those is refused, and so is a wrong count. */
    @Test
    void legacyVtkWithCellDataOnly() throws Exception {
        String start = "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 3 2\n";
        Path cells = dir.resolve("cells.vtk");
        Files.write(cells, concat(start + "CELL_DATA 4\nSCALARS c float 1\nLOOKUP_TABLE default\n", new byte[16]));
        assertFails(cells, ReadOptions.defaults(), cells, "holds only cell data (CELL_DATA), no POINT_DATA SCALARS");
        Path wrong = dir.resolve("wrong.vtk");
        Files.write(wrong, concat(start + "CELL_DATA 18\nSCALARS c float 1\nLOOKUP_TABLE default\n", new byte[72]));
        assertFails(
                wrong,
                ReadOptions.defaults(),
                wrong,
                "CELL_DATA 18 does not match DIMENSIONS 3 3 2 (cells between the points: 4)");
    }

    private static byte[] concat(String text, byte[] data) {
        byte[] head = text.getBytes(StandardCharsets.US_ASCII), all = Arrays.copyOf(head, head.length + data.length);
        System.arraycopy(data, 0, all, head.length, data.length);
        return all;
    }

    @Test
    void unevenlySpacedDicomSlices() throws Exception {
        Volume v = volume(VoxelType.UINT8);
        DicomWriter.series(v, dir, DicomWriter.Syntax.IMPLICIT_LITTLE);
        Files.delete(dir.resolve("slice5.dcm"));
        assertFails(dir, ReadOptions.defaults(), dir.resolve("slice4.dcm"), "evenly spaced slices (is one missing?)");
    }

    @Test
    void vtiArrayHeaderThatLies() throws Exception {
        Path vti = dir.resolve("lies.vti");
        FormatWriters.vti(
                volume(VoxelType.UINT8),
                vti,
                ByteOrder.LITTLE_ENDIAN,
                FormatWriters.VtiData.APPENDED_RAW,
                false,
                false);
        Files.writeString(
                vti,
                Files.readString(vti, StandardCharsets.ISO_8859_1).replace("0 36 0 22 0 10", "0 36 0 22 0 11"),
                StandardCharsets.ISO_8859_1);
        assertFails(vti, ReadOptions.defaults(), vti, "array holds 9361 bytes where its extent needs 10212");
    }

    @Test
    void slcRunsThatOverrunTheSlice() throws Exception {
        Path slc = dir.resolve("overrun.slc");
        Files.write(
                slc,
                FormatWriters.concat(
                        "11111\n2 2 1 8\n1 1 1\n1 6 0 1\n0 0 X3 X".getBytes(StandardCharsets.US_ASCII),
                        new byte[] {5, 7, 0}));
        assertFails(slc, ReadOptions.defaults(), slc, "slice 0 has a run-length code that overruns the slice");
    }

    @Test
    void volvisDatOfTheWrongSize() throws Exception {
        Path dat = dir.resolve("v.dat");
        Files.write(dat, new byte[] {4, 0, 4, 0, 4, 0, 1, 2, 3});
        assertFails(
                dat, ReadOptions.defaults(), dat, "holds 3 bytes of voxels, less than the 128 bytes of 4x4x4 uint16");
    }

    @Test
    void unknownFormatAndMissingFile() throws Exception {
        Path unknown = dir.resolve("mystery.bin");
        Files.write(unknown, new byte[64]);
        assertFails(unknown, ReadOptions.defaults(), unknown, "needs its layout (option --raw NX NY NZ TYPE ENDIAN");
        Path missing = dir.resolve("missing.nrrd");
        assertFails(missing, ReadOptions.defaults(), missing, "file not found");
        assertFails(dir.resolve("gone.bin"), ReadOptions.defaults(), dir.resolve("gone.bin"), "no such file or folder");
    }

    @Test
    void nonFiniteVoxelsFailUnlessReplaced() throws Exception {
        Path file = dir.resolve("nan.raw");
        ByteBuffer floats = ByteBuffer.allocate(NX * NY * NZ * 4).order(ByteOrder.LITTLE_ENDIAN);
        floats.putFloat(4 * (3 + NX * (2 + NY)), Float.NaN).putFloat(8, Float.NEGATIVE_INFINITY);
        Files.write(file, floats.array());
        assertFails(
                file,
                raw(VoxelType.FLOAT32, NZ),
                file,
                "voxel (2, 0, 0) is -Infinity; option --replace-nan VALUE reads such voxels");
        Volume v = Volumes.read(
                file, raw(VoxelType.FLOAT32, NZ).replaceNonFinite(-1).build());
        assertEquals(-1, v.value(3, 2, 1));
        assertEquals(-1, v.value(2, 0, 0));
        assertEquals(-1, v.min());
        assertEquals(0, v.max());
    }

    @Test
    void progressRunsToOneAndCancellationStopsTheRead() throws Exception {
        Path nrrd = dir.resolve("v.nhdr");
        FormatWriters.nrrd(volume(VoxelType.INT16), nrrd, ByteOrder.BIG_ENDIAN, true, FormatWriters.NrrdData.PATTERN);
        List<Double> fractions = new ArrayList<>();
        Volumes.read(
                nrrd,
                ReadOptions.builder()
                        .progress((stage, fraction) -> fractions.add(fraction))
                        .build());
        for (int n = 1; n < fractions.size(); n++)
            assertTrue(fractions.get(n) >= fractions.get(n - 1), fractions.toString());
        assertEquals(1.0, fractions.get(fractions.size() - 1));
        int[] polls = {0};
        ReadOptions cancelled =
                ReadOptions.builder().cancelled(() -> ++polls[0] > 3).build();
        assertThrows(CancellationException.class, () -> Volumes.read(nrrd, cancelled));
    }

    private static Volume volume(VoxelType type) {
        return TestVolumes.random(NX, NY, NZ, type, 1, 0);
    }

    private static ReadOptions.Builder raw(VoxelType type, int nz) {
        return ReadOptions.builder().raw(NX, NY, nz, type, ByteOrder.LITTLE_ENDIAN, 1, 1, 1);
    }

    private static void assertFails(Path path, ReadOptions.Builder options, Path named, String problem) {
        assertFails(path, options.build(), named, problem);
    }

    /** Reading fails with a VolumeException whose message names {@code named} and states {@code problem}. */
    static VolumeException assertFails(Path path, ReadOptions options, Path named, String problem) {
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(path, options));
        assertTrue(
                e.getMessage().contains(named.getFileName().toString()),
                "names " + named.getFileName() + ": " + e.getMessage());
        assertTrue(e.getMessage().contains(problem), "says '" + problem + "': " + e.getMessage());
        assertFalse(
                e.getMessage().matches("(?s).*(ReadOptions|Volumes\\.|[a-z]+[A-Z]\\w*\\(|\\w\\(\\)).*"),
                "names no Java API: " + e);
        return e;
    }

    private static void patch(Path file, byte[] bytes, int at) throws IOException {
        byte[] all = Files.readAllBytes(file);
        System.arraycopy(bytes, 0, all, at, bytes.length);
        Files.write(file, all);
    }
}
