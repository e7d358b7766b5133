package tiger.ui;

import java.awt.Color;
import tiger.math.Rgba;

/** Conversions between the model's straight {@link Rgba} and AWT colours, 8 bits per channel. */
final class RgbaColors {
    private RgbaColors() {}

    static Color toColor(Rgba c) {
        return new Color(channel(c.r()), channel(c.g()), channel(c.b()), channel(c.a()));
    }

    static Color opaque(Rgba c) {
        return new Color(channel(c.r()), channel(c.g()), channel(c.b()));
    }

    /** {@code colour}'s RGB with {@code alpha}; the AWT colour's own alpha is ignored. */
    static Rgba of(Color colour, double alpha) {
        return new Rgba(colour.getRed() / 255.0, colour.getGreen() / 255.0, colour.getBlue() / 255.0, alpha);
    }

    static Rgba withAlpha(Rgba c, double alpha) {
        return new Rgba(c.r(), c.g(), c.b(), alpha);
    }

    /** Non-premultiplied ARGB, as {@code TYPE_INT_ARGB} images store it. */
    static int argb(float r, float g, float b, float a) {
        return channel(a) << 24 | channel(r) << 16 | channel(g) << 8 | channel(b);
    }

    private static int channel(double x) {
        return (int) Math.round(x * 255);
    }
}
