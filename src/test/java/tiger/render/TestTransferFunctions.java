package tiger.render;

import java.util.List;
import tiger.math.Rgba;
import tiger.tf.TransferFunctionImage;

/** Transfer functions made in code for the renderer tests. */
public final class TestTransferFunctions {
    private TestTransferFunctions() {}

    /** A 1D TF: transparent below 0.3, then a colour ramp with opacity rising to 0.6. */
    public static TransferFunctionImage ramp1D() {
        return colourRamp(v -> v < 0.3f ? 0 : Math.min(0.6f, (v - 0.3f) * 1.5f));
    }

    /**
     * A 1D TF whose opacity is a curve (transparent below 0.3, then a quarter sine up to 0.6), so that no few linear
     * pieces make it and the renderer fetches it from its texture.
     */
    public static TransferFunctionImage curved1D() {
        return colourRamp(v -> v < 0.3 ? 0 : 0.6 * Math.sin(Math.PI / 2 * (v - 0.3) / 0.7));
    }

    /** A 2D TF: opacity rises with gradient magnitude (boundaries), colour with value. */
    public static TransferFunctionImage boundaries2D() {
        int w = 128, h = 64;
        float[] t = new float[w * h * 4];
        for (int row = 0; row < h; row++) {
            float y = (row + 0.5f) / h;
            for (int k = 0; k < w; k++) {
                float v = (k + 0.5f) / w;
                int at = 4 * (row * w + k);
                t[at] = 0.9f * v + 0.1f;
                t[at + 1] = 0.5f;
                t[at + 2] = 1 - v;
                t[at + 3] = Math.min(1, 0.8f * y) * (v > 0.2f ? 1 : 0);
            }
        }
        return TransferFunctionImage.fromRgba(w, h, t);
    }

    /**
     * Two isosurfaces for the tests that run every scheme (the others ignore them): a faint one low in the range and
     * an opaque one higher up.
     */
    public static List<IsoSurface> isoSurfaces() {
        return List.of(
                new IsoSurface(0.35, new Rgba(0.4, 0.6, 1, 0.3)), new IsoSurface(0.6, new Rgba(1, 0.86, 0.64, 1)));
    }

    /** The same straight colour and opacity at every value: a constant-density medium. */
    public static TransferFunctionImage constant(float r, float g, float b, float alpha) {
        return TransferFunctionImage.fromRgba(1, 1, new float[] {r, g, b, alpha});
    }

    /** A 1D TF of one opacity at every value and a colour that changes with it, so a pixel shows where it sampled. */
    public static TransferFunctionImage colourRamp(float alpha) {
        return colourRamp(v -> alpha);
    }

    /** 256 texels of a colour ramp over the value (red up, green peaking mid-way, blue down) with the given opacity. */
    private static TransferFunctionImage colourRamp(java.util.function.DoubleUnaryOperator opacity) {
        int w = 256;
        float[] t = new float[w * 4];
        for (int k = 0; k < w; k++) {
            float v = (k + 0.5f) / w;
            t[4 * k] = v;
            t[4 * k + 1] = 1 - Math.abs(2 * v - 1);
            t[4 * k + 2] = 1 - v;
            t[4 * k + 3] = (float) opacity.applyAsDouble(v);
        }
        return TransferFunctionImage.fromRgba(w, 1, t);
    }
}
