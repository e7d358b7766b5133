package tiger.volume;

import tiger.math.Vec3;

/**
 * The letters a clinical viewer writes for a direction in the patient (RAS+: x towards the patient's right, y anterior,
 * z superior): the patient axis it runs most along ({@code R}, {@code L}, {@code A}, {@code P}, {@code S}, {@code I}),
 * followed by the next one when the direction lies near the diagonal between the two ({@code LA} for a direction
 * halfway between left and anterior). Also the map from the display frame of docs/rendering.md section 7 to RAS+.
 */
public final class PatientDirection {
    /**
     * How far, in degrees, from the axis it runs most along a direction must turn towards the next axis to be
     * named by both: from 30° on, within 15° of their diagonal.
     */
    public static final double TWO_LETTER_ANGLE = 30;

    private static final String POSITIVE = "RAS", NEGATIVE = "LPI";
    private static final double TWO_LETTER_RATIO = Math.tan(Math.toRadians(TWO_LETTER_ANGLE));

    private PatientDirection() {}

    /**
     * {@return the letters of {@code ras}: one, or two when it lies near the diagonal between two patient axes}
     * @param ras a direction in RAS+ coordinates, of any length but zero
     * @throws IllegalArgumentException when {@code ras} is zero or not finite
     */
    public static String of(Vec3 ras) {
        double length = ras.length();
        if (!(length > 0) || Double.isInfinite(length)) {
            throw new IllegalArgumentException("a direction needs a non-zero finite vector, got " + ras);
        }
        int first = 0;
        for (int axis = 1; axis < 3; axis++) if (Math.abs(ras.get(axis)) > Math.abs(ras.get(first))) first = axis;
        int second = -1;
        for (int axis = 0; axis < 3; axis++) {
            if (axis != first && (second < 0 || Math.abs(ras.get(axis)) > Math.abs(ras.get(second)))) second = axis;
        }
        String letters = letter(ras, first);
        return Math.abs(ras.get(second)) >= TWO_LETTER_RATIO * Math.abs(ras.get(first))
                ? letters + letter(ras, second)
                : letters;
    }

    /**
     * {@return {@code display}, a vector of the display frame D = (L, S, A), in RAS+ coordinates: {@code (−x, z, y)}}
     * @param display a vector of the display frame
     */
    public static Vec3 rasOfDisplay(Vec3 display) {
        return new Vec3(-display.x(), display.z(), display.y());
    }

    /**
     * {@return {@code ras}, a RAS+ vector, in the display frame D = (L, S, A): {@code (−x, z, y)}, the inverse of
     * {@link #rasOfDisplay} (the map is its own inverse)}
     * @param ras a vector in RAS+ coordinates
     */
    public static Vec3 displayOfRas(Vec3 ras) {
        return rasOfDisplay(ras);
    }

    private static String letter(Vec3 ras, int axis) {
        return String.valueOf(letter(axis, ras.get(axis) >= 0));
    }

    /** The letter of RAS+ axis {@code axis} (0, 1, 2) towards its positive end (R, A, S) or its negative one (L, P, I). */
    static char letter(int axis, boolean positive) {
        return (positive ? POSITIVE : NEGATIVE).charAt(axis);
    }
}
