package tiger.tf;

import java.util.List;
import tiger.math.Rgba;
import tiger.volume.ValueRange;

/**
 * Ready-made TFs: the thesis's four test TFs, in normalized values, and CT presets placed by Hounsfield units.
 * A CT preset needs the range its volume was normalized with (docs/rendering.md section 2); {@link #CT_RANGE} is the
 * usual one of 12-bit CT.
 */
public final class TransferFunctionPresets {
    /** The HU range of 12-bit CT stored from −1024 (air) up: the default normalization of the CT presets. */
    public static final ValueRange CT_RANGE = new ValueRange(-1024, 3071);

    /** A preset as a menu lists it. */
    public record Preset(String name, TransferFunction transferFunction) {}

    private TransferFunctionPresets() {}

    /**
     * {@return every preset, the CT ones normalized over {@code ctRange}}
     * @param ctRange the physical range CT volumes are normalized over
     */
    public static List<Preset> all(ValueRange ctRange) {
        return List.of(
                new Preset("Dark ramp to white", darkRampToWhite()),
                new Preset("Narrow band at high values", highBand()),
                new Preset("Band in the middle", middleBand()),
                new Preset("Boundaries by gradient (2D)", gradientBoundaries()),
                new Preset("CT bone", ctBone(ctRange)),
                new Preset("CT skin", ctSkin(ctRange)),
                new Preset("Industrial CT", industrialCt()));
    }

    /**
     * For industrial CT such as the engine block: a faint blue for the casing (values 0.33 to 0.66) over warm,
     * nearly opaque dense parts (0.72 and up), so the inside shows through the outside.
     * @return the preset
     */
    public static TransferFunction1D industrialCt() {
        return TransferFunction1D.of(
                point(0, 0, 0, 0, 0),
                point(0.33, 0.2, 0.4, 0.8, 0),
                point(0.45, 0.35, 0.6, 1, 0.012),
                point(0.66, 0.5, 0.7, 1, 0.015),
                point(0.72, 1, 0.55, 0.2, 0.35),
                point(1, 1, 1, 0.9, 0.8));
    }

    /**
     * Thesis TF 1: dark colours over the lower values, brightening to white as opacity ramps up to 1.
     * @return the preset
     */
    public static TransferFunction1D darkRampToWhite() {
        return TransferFunction1D.of(point(0, 0, 0, 0, 0), point(0.6, 0.25, 0.22, 0.2, 0.3), point(1, 1, 1, 1, 1));
    }

    /**
     * Thesis TF 2: only a narrow band near the top of the range, nearly opaque; the rest clear.
     * @return the preset
     */
    public static TransferFunction1D highBand() {
        return TransferFunction1D.of(
                point(0.76, 1, 0.95, 0.85, 0), point(0.82, 1, 0.95, 0.85, 0.9), point(0.88, 1, 0.95, 0.85, 0));
    }

    /**
     * Thesis TF 3: a half-opaque band with a flat top around the middle of the range.
     * @return the preset
     */
    public static TransferFunction1D middleBand() {
        return TransferFunction1D.of(
                point(0.38, 0.9, 0.45, 0.3, 0),
                point(0.46, 0.9, 0.45, 0.3, 0.6),
                point(0.54, 0.95, 0.6, 0.35, 0.6),
                point(0.62, 0.95, 0.6, 0.35, 0));
    }

    /**
     * Thesis TF 4, over gradient magnitude: two Kniss triangles on the boundaries at values 0.3 and 0.65. Their
     * footprint widens with gradient magnitude, so opacity rises with it: steep boundaries show, homogeneous
     * regions stay clear.
     * @return the preset
     */
    public static TransferFunction2D gradientBoundaries() {
        return TransferFunction2D.of(
                new TriangleWidget(0.3, 0.3, 1, new Rgba(0.95, 0.65, 0.5, 0.35), 0.7),
                new TriangleWidget(0.65, 0.35, 1, new Rgba(1, 0.97, 0.9, 0.9), 0.5));
    }

    /**
     * CT bone: clear below 150 HU, cream through 300–700 HU, nearly opaque white for dense bone.
     * @param range the physical range the volume is normalized over (HU)
     * @return the preset
     */
    public static TransferFunction1D ctBone(ValueRange range) {
        return TransferFunction1D.of(
                hu(range, 150, 0.9, 0.8, 0.65, 0),
                hu(range, 300, 0.93, 0.85, 0.72, 0.35),
                hu(range, 700, 1, 0.96, 0.88, 0.8),
                hu(range, 1500, 1, 1, 1, 0.95));
    }

    /**
     * CT skin: clear air, a flesh-toned surface rising over the air–skin boundary (−600 to −100 HU), then steady.
     * @param range the physical range the volume is normalized over (HU)
     * @return the preset
     */
    public static TransferFunction1D ctSkin(ValueRange range) {
        return TransferFunction1D.of(
                hu(range, -600, 0.85, 0.55, 0.45, 0),
                hu(range, -350, 0.9, 0.65, 0.55, 0.25),
                hu(range, -100, 0.95, 0.75, 0.65, 0.4),
                hu(range, 300, 1, 0.85, 0.78, 0.4));
    }

    private static ControlPoint point(double position, double r, double g, double b, double a) {
        return new ControlPoint(position, new Rgba(r, g, b, a));
    }

    private static ControlPoint hu(ValueRange range, double hu, double r, double g, double b, double a) {
        return point(range.normalize(hu), r, g, b, a);
    }
}
