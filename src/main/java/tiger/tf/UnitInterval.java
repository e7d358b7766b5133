package tiger.tf;

import java.util.Objects;
import tiger.math.Rgba;

/** The model's argument checks: normalized coordinates and colour channels lie in [0, 1]. */
final class UnitInterval {
    private UnitInterval() {}

    static double require(double x, String name) {
        if (!(x >= 0 && x <= 1)) throw new IllegalArgumentException(name + " must lie in [0, 1], got " + x);
        return x;
    }

    static Rgba requireColour(Rgba colour, String name) {
        Objects.requireNonNull(colour, name);
        require(colour.r(), name + " red");
        require(colour.g(), name + " green");
        require(colour.b(), name + " blue");
        require(colour.a(), name + " opacity");
        return colour;
    }

    static double requireFinite(double x, String name) {
        if (!Double.isFinite(x)) throw new IllegalArgumentException(name + " must be finite, got " + x);
        return x;
    }
}
