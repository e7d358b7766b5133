package tiger.volume.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * What a NIfTI header gets wrong but can still be read is said on the volume, not silently fixed: a pixdim of 0
 * or NaN read as 1, a NaN scl_slope read as no scaling. A clean header warns of nothing.
 */
class NiftiWarningsTest {
    private static final Volume SEED = TestVolumes.random(4, 3, 2, VoxelType.INT16, 2, -5);

    @Test
    void aCleanHeaderWarnsOfNothing(@TempDir Path dir) throws Exception {
        Volume v = read(dir, 80, 0.5f);
        assertEquals(List.of(), v.warnings());
        assertEquals(SEED.min(), v.min());
    }

    @Test
    void aZeroOrNaNPixdimIsReadAsOneAndSaid(@TempDir Path dir) throws Exception {
        Volume zero = read(dir, 84, 0f);
        assertEquals(1, zero.sy());
        assertEquals(List.of("pixdim[2] is 0.0: spacing read as 1"), zero.warnings());
        Volume nan = read(dir, 88, Float.NaN);
        assertEquals(1, nan.sz());
        assertEquals(List.of("pixdim[3] is NaN: spacing read as 1"), nan.warnings());
    }

    @Test
    void aNaNSlopeLeavesTheDataUnscaledAndSaysSo(@TempDir Path dir) throws Exception {
        Volume v = read(dir, 112, Float.NaN);
        assertEquals(1, v.slope());
        assertEquals(0, v.intercept());
        assertEquals(1, v.warnings().size(), v.warnings().toString());
        assertTrue(
                v.warnings().get(0).startsWith("scl_slope is NaN"), v.warnings().get(0));
    }

    /** The seed as NIfTI with the header's float at {@code offset} set to {@code value}. */
    private static Volume read(Path dir, int offset, float value) throws IOException, VolumeException {
        Path file = dir.resolve("v" + offset + ".nii");
        FormatWriters.nifti(SEED, file, ByteOrder.LITTLE_ENDIAN, false);
        byte[] bytes = Files.readAllBytes(file);
        ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN).putFloat(offset, value);
        Files.write(file, bytes);
        return Volumes.read(file);
    }
}
