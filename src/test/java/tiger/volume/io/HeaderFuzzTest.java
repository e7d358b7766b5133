package tiger.volume.io;

import com.code_intelligence.jazzer.api.FuzzedDataProvider;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Comparator;
import java.util.stream.Stream;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * Fuzzes every header parser with Jazzer: a small valid file of the format, damaged by the fuzzer's edits (bytes
 * overwritten, inserted, cut out, the file truncated or replaced outright), must read or fail with a
 * VolumeException; any other exception, a hang or running out of memory is a finding. Without {@code JAZZER_FUZZ}
 * each target runs once on the empty input, which reads the undamaged file. To fuzz one target for its
 * {@code maxDuration}:
 * {@code JAZZER_FUZZ=1 mvn -B -Dtiger.build=target-fuzz test -Dtest='HeaderFuzzTest#nrrd'}.
 * What fuzzing finds becomes a case in {@link BadInputTest}.
 */
class HeaderFuzzTest {
    private static final Volume SEED = TestVolumes.random(5, 4, 3, VoxelType.INT16, 1, 0);
    private static final Volume SEED_8BIT = TestVolumes.random(5, 4, 3, VoxelType.UINT8, 1, 0);
    private static final int MAX_EDITS = 8;

    /** Writes a valid file of one format. */
    interface SeedWriter {
        void write(Path file) throws IOException;
    }

    @FuzzTest(maxDuration = "60s")
    void nrrd(FuzzedDataProvider edits) throws IOException {
        readDamaged(
                edits,
                "v.nrrd",
                f -> FormatWriters.nrrd(
                        SEED, f, ByteOrder.BIG_ENDIAN, edits.consumeBoolean(), FormatWriters.NrrdData.ATTACHED));
    }

    @FuzzTest(maxDuration = "60s")
    void metaImage(FuzzedDataProvider edits) throws IOException {
        readDamaged(
                edits,
                "v.mha",
                f -> FormatWriters.metaImage(SEED, f, ByteOrder.LITTLE_ENDIAN, edits.consumeBoolean(), true));
    }

    @FuzzTest(maxDuration = "60s")
    void nifti(FuzzedDataProvider edits) throws IOException {
        readDamaged(edits, "v.nii", f -> FormatWriters.nifti(SEED, f, ByteOrder.LITTLE_ENDIAN, false));
    }

    @FuzzTest(maxDuration = "60s")
    void mgh(FuzzedDataProvider edits) throws IOException {
        boolean gzip = edits.consumeBoolean();
        readDamaged(edits, gzip ? "v.mgz" : "v.mgh", f -> {
            byte[] file = FormatWriters.concat(
                    MghReaderTest.header(4, 1, new double[] {-1, 0, 0, 0, 0, 1, 0, 1, 0}, new double[] {1, 2, 3}),
                    TestVolumes.storedBytes(MghReaderTest.SEED, ByteOrder.BIG_ENDIAN));
            Files.write(f, gzip ? FormatWriters.gzip(file) : file);
        });
    }

    @FuzzTest(maxDuration = "60s")
    void afni(FuzzedDataProvider edits) throws Exception {
        Path folder = Files.createTempDirectory("fuzz-afni");
        try {
            ByteOrder order = edits.consumeBoolean() ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN;
            boolean gzip = edits.consumeBoolean();
            String real = edits.consumeBoolean() ? "-3 0 0 66 0 -3 0 87 0 0 3 -54" : null;
            Path head = AfniReaderTest.write(folder, order, gzip, AfniReaderTest.attributes(order, real));
            damage(edits.consumeBoolean() ? head : folder.resolve(gzip ? "v+orig.BRIK.gz" : "v+orig.BRIK"), edits);
            read(head);
        } finally {
            delete(folder);
        }
    }

    @FuzzTest(maxDuration = "60s")
    void parRec(FuzzedDataProvider edits) throws Exception {
        Path folder = Files.createTempDirectory("fuzz-parrec");
        try {
            Path par = ParRecReaderTest.write(folder, ParRecReaderTest.imageLines(1));
            damage(edits.consumeBoolean() ? par : folder.resolve("v.REC"), edits);
            read(par);
        } finally {
            delete(folder);
        }
    }

    @FuzzTest(maxDuration = "60s")
    void dicom(FuzzedDataProvider edits) throws IOException {
        Path folder = Files.createTempDirectory("fuzz-dicom");
        try {
            DicomWriter.series(SEED, folder, edits.pickValue(DicomWriter.Syntax.values()));
            damage(folder.resolve("slice1.dcm"), edits);
            read(folder);
        } finally {
            delete(folder);
        }
    }

    @FuzzTest(maxDuration = "60s")
    void volvisDat(FuzzedDataProvider edits) throws IOException {
        readDamaged(edits, "v.dat", f -> FormatWriters.volvisDat(SEED, f));
    }

    @FuzzTest(maxDuration = "60s")
    void legacyVtk(FuzzedDataProvider edits) throws IOException {
        readDamaged(edits, "v.vtk", f -> FormatWriters.legacyVtk(SEED, f, edits.consumeBoolean()));
    }

    @FuzzTest(maxDuration = "60s")
    void vti(FuzzedDataProvider edits) throws IOException {
        readDamaged(
                edits,
                "v.vti",
                f -> FormatWriters.vti(
                        SEED,
                        f,
                        ByteOrder.LITTLE_ENDIAN,
                        edits.pickValue(FormatWriters.VtiData.values()),
                        edits.consumeBoolean(),
                        edits.consumeBoolean()));
    }

    @FuzzTest(maxDuration = "60s")
    void slc(FuzzedDataProvider edits) throws IOException {
        readDamaged(edits, "v.slc", f -> FormatWriters.slc(SEED_8BIT, f));
    }

    @FuzzTest(maxDuration = "60s")
    void omeZarr(FuzzedDataProvider edits) throws IOException {
        Path folder = Files.createTempDirectory("fuzz-zarr");
        try {
            Path store = folder.resolve("v.ome.zarr");
            tiger.volume.zarr.OmeZarrWriter.write(SEED, store);
            damage(store.resolve(edits.pickValue(new String[] {".zattrs", "0/.zarray", "0/0.0.0"})), edits);
            read(store);
        } finally {
            delete(folder);
        }
    }

    @FuzzTest(maxDuration = "60s")
    void minc(FuzzedDataProvider edits) throws IOException {
        String seed = edits.pickValue(new String[] {"tiny.mnc", "minc1_4d.mnc"});
        readDamaged(edits, "v.mnc", f -> Files.copy(MincReaderTest.resource(seed), f));
    }

    static void readDamaged(FuzzedDataProvider edits, String name, SeedWriter seed) throws IOException {
        Path folder = Files.createTempDirectory("fuzz");
        try {
            Path file = folder.resolve(name);
            seed.write(file);
            damage(file, edits);
            read(file);
        } finally {
            delete(folder);
        }
    }

    static void read(Path path) {
        try {
            Volumes.read(path);
        } catch (VolumeException expected) {
            // bad input reported as it should be
        }
    }

    /** Applies the fuzzer's edits to the file. */
    static void damage(Path file, FuzzedDataProvider edits) throws IOException {
        byte[] bytes = Files.readAllBytes(file);
        int count = edits.consumeInt(0, MAX_EDITS);
        for (int n = 0; n < count && edits.remainingBytes() > 0; n++) {
            int at = edits.consumeInt(0, bytes.length);
            switch (edits.consumeInt(0, 4)) {
                case 0:
                    if (at < bytes.length) bytes[at] = edits.consumeByte();
                    break;
                case 1:
                    byte[] inserted = edits.consumeBytes(16);
                    byte[] longer = Arrays.copyOf(bytes, bytes.length + inserted.length);
                    System.arraycopy(inserted, 0, longer, at, inserted.length);
                    System.arraycopy(bytes, at, longer, at + inserted.length, bytes.length - at);
                    bytes = longer;
                    break;
                case 2:
                    int end = Math.min(bytes.length, at + edits.consumeInt(1, 64));
                    byte[] shorter = Arrays.copyOf(bytes, bytes.length - (end - at));
                    System.arraycopy(bytes, end, shorter, at, bytes.length - end);
                    bytes = shorter;
                    break;
                case 3:
                    bytes = Arrays.copyOf(bytes, at);
                    break;
                default:
                    bytes = edits.consumeRemainingAsBytes();
                    break;
            }
        }
        Files.write(file, bytes);
    }

    static void delete(Path folder) throws IOException {
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path p : (Iterable<Path>) files.sorted(Comparator.reverseOrder())::iterator) Files.delete(p);
        }
    }
}
