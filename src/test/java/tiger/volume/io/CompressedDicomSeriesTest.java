package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static tiger.volume.io.SharedDatasets.folder;

import java.nio.file.Path;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import tiger.volume.Volume;

/**
 * The VHF head series transcoded losslessly (see ../shared/datasets/README.md: GDCM 3.2.6, checked with pydicom)
 * reads voxel for voxel as the uncompressed series: RLE Lossless decoded here, JPEG Lossless process 14 through
 * TwelveMonkeys' ImageIO reader, whose 16-bit output must be exact. Skipped, naming the folder, when absent.
 */
class CompressedDicomSeriesTest {
    @ParameterizedTest
    @ValueSource(strings = {"vhf_head_ct_rle", "vhf_head_ct_jpegll"})
    void readsAsTheUncompressedSeries(String name) throws Exception {
        Path compressed = folder(name).resolve("dicom");
        Volume expected = Volumes.read(folder("vhf_head_ct").resolve("dicom")), actual = Volumes.read(compressed);
        assertEquals(expected.toString(), actual.toString());
        assertEquals(expected.intercept(), actual.intercept());
        assertEquals(expected.slope(), actual.slope());
        assertEquals(expected.data(), actual.data(), "every stored voxel");
        assertEquals(expected.min(), actual.min());
        assertEquals(expected.max(), actual.max());
    }
}
