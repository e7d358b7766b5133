package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.util.Random;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import tiger.core.GLTestContext;
import tiger.core.TextureFormat;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * What the renderer keeps of the types a float cannot hold: int32, uint32 and float64 go up as R32F, rounded to
 * the nearest float, so a texel is within 2^-24 of the largest magnitude of its stored value (float64 after its
 * power-of-two scale). Measured through the slice pass against the exact value, in units of the data range: the
 * loss is nil for the full-range data here and grows as the range shrinks beside the magnitude (2^24 ± 1000, or
 * 1000 ± 1), since the shader normalizes in float too. The measured numbers are printed for docs/formats.md.
 */
@Tag("gl")
class WideVoxelTypesGLTest {
    private static final int NX = 33, NY = 17, NZ = 5;

    @ParameterizedTest
    @CsvSource({
        "INT32, 0, 2147483647",
        "UINT32, 0, 4294967295",
        "INT32, 16777216, 1000",
        "FLOAT64, 0, 1e200",
        "FLOAT64, 1000, 1"
    })
    void slicesKeepTheValuesToFloatPrecision(VoxelType type, double offset, double spread) throws Exception {
        Volume.Builder b = Volume.builder(NX, NY, NZ, type);
        ByteBuffer d = b.allocate();
        Random r = new Random(11);
        for (int n = 0; n < NX * NY * NZ; n++) {
            double g = r.nextDouble() * 2 - 1;
            switch (type) {
                case INT32:
                    d.putInt((int) Math.round(offset + spread * g));
                    break;
                case UINT32:
                    d.putInt((int) (long) (spread * (g + 1) / 2));
                    break;
                default:
                    d.putDouble(offset + spread * g);
            }
        }
        Volume v = b.build();
        ValueRange range = ValueRange.of(v);
        double largest = Math.max(Math.abs(v.min()), Math.abs(v.max()));
        // a texel within half an ulp (2^-24 relative) of the largest magnitude, and the shader's float normalization
        // t·scale + offset, whose terms are as large as largest/range: a few such ulps, then 2e-6 (SliceEffectGLTest)
        double bound = 3 * 0x1p-24 * (largest / (range.hi() - range.lo()) + 1) + 2e-6;
        double worst = GLTestContext.get().call(gl -> {
            VolumeTexture tex = new VolumeTexture(v);
            assertEquals(TextureFormat.R32F, tex.format());
            tex.upload(gl);
            SliceEffect slice = new SliceEffect(gl, tex);
            try {
                double err = 0;
                for (int k = 0; k < NZ; k++) {
                    slice.setSlice(gl, SliceAxis.Z, k);
                    slice.render(gl);
                    float[] got = slice.values(gl);
                    for (int p = 0; p < got.length; p++) {
                        err = Math.max(err, Math.abs(got[p] - range.normalize(v.value(p % NX, p / NX, k))));
                    }
                }
                return err;
            } finally {
                slice.dispose(gl);
                tex.dispose(gl);
            }
        });
        System.out.printf(
                "%s offset %g spread %g: worst %.3g of the range (bound %.3g)%n", type, offset, spread, worst, bound);
        assertTrue(worst <= bound, type + ": worst " + worst + " of the range, bound " + bound);
    }
}
