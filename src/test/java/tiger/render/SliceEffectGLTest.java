package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.ByteBuffer;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import tiger.core.GLObjectCounter;
import tiger.core.GLTestContext;
import tiger.core.TextureFormat;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * A volume of odd size uploaded to a 3D texture and drawn through the slice pass comes back exact: every voxel of
 * the slices read, on each axis, equals its stored value once the normalized float is mapped back to data units.
 */
@Tag("gl")
class SliceEffectGLTest {
    private static final int NX = 37, NY = 23, NZ = 11;

    static Volume randomVolume(VoxelType type, long seed) {
        Volume.Builder b = Volume.builder(NX, NY, NZ, type).spacing(1, 1, 2);
        ByteBuffer d = b.allocate();
        Random r = new Random(seed);
        for (int i = 0; i < NX * NY * NZ; i++) {
            switch (type) {
                case UINT8:
                case INT8:
                    d.put((byte) r.nextInt(256));
                    break;
                case UINT16:
                case INT16:
                    d.putShort((short) r.nextInt(65536));
                    break;
                case INT32:
                case UINT32:
                    d.putInt(r.nextInt());
                    break;
                case FLOAT64:
                    d.putDouble(r.nextGaussian() * 1e200);
                    break;
                default:
                    d.putFloat((float) r.nextGaussian() * 1000f);
            }
        }
        return b.build();
    }

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void slicesReturnTheStoredVoxels(VoxelType type) throws Exception {
        Volume vol = randomVolume(type, type.ordinal());
        ValueRange range = ValueRange.of(vol);
        GLTestContext.get().run(gl -> {
            int before = GLObjectCounter.of(gl).total();
            for (TextureFormat format : formats(type)) {
                VolumeTexture tex = new VolumeTexture(vol, format);
                tex.upload(gl);
                SliceEffect slice = new SliceEffect(gl, tex);
                try {
                    for (SliceAxis axis : SliceAxis.values()) {
                        int n = axis == SliceAxis.X ? NX : axis == SliceAxis.Y ? NY : NZ;
                        for (int index : new int[] {0, n / 2, n - 1}) {
                            slice.setSlice(gl, axis, index);
                            slice.render(gl);
                            float[] v = slice.values(gl);
                            int w = slice.target().width();
                            for (int p = 0; p < v.length; p++) {
                                int c = p % w, row = p / w;
                                int i = axis == SliceAxis.X ? index : c;
                                int j = axis == SliceAxis.Y ? index : (axis == SliceAxis.X ? c : row);
                                int k = axis == SliceAxis.Z ? index : row;
                                double expected = range.normalize(vol.value(i, j, k));
                                // float32 data keeps float precision; integers must round back to the stored value;
                                // 32-bit integers and float64 are rounded to floats on upload: 2^-24 of their range
                                double tol = !type.fitsFloat()
                                        ? 1.2e-7 + 2e-6
                                        : type == VoxelType.FLOAT32 ? 2e-6 : 0.25 / (range.hi() - range.lo());
                                assertEquals(
                                        expected,
                                        v[p],
                                        tol,
                                        type + " as " + format + " " + axis + "=" + index + " voxel (" + i + "," + j
                                                + "," + k + ")");
                            }
                        }
                    }
                } finally {
                    slice.dispose(gl);
                    tex.dispose(gl);
                }
            }
            assertEquals(before, GLObjectCounter.of(gl).total(), "every GL object freed");
            return null;
        });
    }

    /** Every format a type can be uploaded as. */
    private static List<TextureFormat> formats(VoxelType type) {
        if (!type.isInteger() || type.bytes() == 4) return List.of(TextureFormat.R32F);
        if (type.bytes() == 2) return List.of(TextureFormat.R32F, TextureFormat.R16);
        return List.of(TextureFormat.R32F, TextureFormat.R16, TextureFormat.R8);
    }

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void valueMappingIsExactAtTheEncodingsEnds(VoxelType type) {
        Volume vol = randomVolume(type, 7);
        for (TextureFormat format : formats(type)) {
            VolumeTexture tex = new VolumeTexture(vol, format);
            float[] m = tex.valueMapping(ValueRange.of(vol));
            // the texel of the minimum and of the maximum must map to 0 and 1
            double[] t = {encode(type, format, vol, vol.min()), encode(type, format, vol, vol.max())};
            assertEquals(0, t[0] * m[0] + m[1], 1e-5, type + " as " + format);
            assertEquals(1, t[1] * m[0] + m[1], 1e-5, type + " as " + format);
            assertEquals(0, tex.valueMapping(new ValueRange(5, 5))[0], "a constant range maps everything to 0");
        }
    }

    @Test
    void aFormatThatCannotHoldTheTypeIsRefused() {
        Volume floats = randomVolume(VoxelType.FLOAT32, 1), shorts = randomVolume(VoxelType.INT16, 1);
        assertThrows(IllegalArgumentException.class, () -> new VolumeTexture(floats, TextureFormat.R16));
        assertThrows(IllegalArgumentException.class, () -> new VolumeTexture(shorts, TextureFormat.R8));
        assertThrows(IllegalArgumentException.class, () -> new VolumeTexture(shorts, TextureFormat.RGBA8));
    }

    @Test
    void integerVolumesAreFloatTexturesUpToTheBudget() {
        assertEquals(TextureFormat.R32F, VolumeTexture.defaultFormat(randomVolume(VoxelType.UINT16, 1)));
        long voxels = VolumeTexture.FLOAT_BUDGET_BYTES / Float.BYTES + 1;
        Volume.Builder b = Volume.builder(1024, 1024, (int) (voxels / (1024 * 1024)) + 1, VoxelType.UINT8);
        b.allocate();
        Volume large = b.build();
        assertEquals(TextureFormat.R16, VolumeTexture.defaultFormat(large));
    }

    /** The texel read of stored value {@code s}. */
    private static double encode(VoxelType type, TextureFormat format, Volume vol, double s) {
        if (format == TextureFormat.R32F && type.isInteger()) return s;
        switch (type) {
            case UINT8:
                return s / 255;
            case INT8:
                return (s + 128) / 255;
            case UINT16:
                return s / 65535;
            case INT16:
                return (s + 32768) / 65535;
            default: // float32 is scaled by the power of two that brings its largest magnitude to [1, 2)
                return s * Math.scalb(1.0, -Math.getExponent(Math.max(Math.abs(vol.min()), Math.abs(vol.max()))));
        }
    }
}
