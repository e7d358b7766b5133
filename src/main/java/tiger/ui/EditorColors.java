package tiger.ui;

import java.awt.Color;
import javax.swing.UIManager;

/**
 * The editors' own colours, derived from the look and feel's so that they suit dark and light themes: read on
 * each paint, as the look and feel may change.
 */
final class EditorColors {
    private EditorColors() {}

    /** Selection and focus. */
    static Color accent() {
        return ui("Component.accentColor", ui("List.selectionBackground", new Color(0x3d7bd9)));
    }

    static Color border() {
        return ui("Component.borderColor", Color.GRAY);
    }

    /** Text and lines drawn over the plots. */
    static Color foreground() {
        return ui("Label.foreground", Color.BLACK);
    }

    /** Behind plots: darker than the panel in a dark theme, lighter in a light one, so the plot stands out. */
    static Color plotBackground() {
        Color panel = ui("Panel.background", Color.LIGHT_GRAY);
        return isDark(panel) ? mix(panel, Color.BLACK, 0.35) : mix(panel, Color.WHITE, 0.7);
    }

    /** Faint guide lines over a plot. */
    static Color grid() {
        return withAlpha(foreground(), 28);
    }

    /** A soft outline that keeps bright lines readable over bright colours. */
    static Color halo() {
        return new Color(0, 0, 0, 110);
    }

    static Color withAlpha(Color c, int alpha) {
        return new Color(c.getRed(), c.getGreen(), c.getBlue(), alpha);
    }

    private static boolean isDark(Color c) {
        return 0.299 * c.getRed() + 0.587 * c.getGreen() + 0.114 * c.getBlue() < 128;
    }

    private static Color mix(Color a, Color b, double t) {
        return new Color(
                (int) Math.round(a.getRed() + (b.getRed() - a.getRed()) * t),
                (int) Math.round(a.getGreen() + (b.getGreen() - a.getGreen()) * t),
                (int) Math.round(a.getBlue() + (b.getBlue() - a.getBlue()) * t));
    }

    private static Color ui(String key, Color fallback) {
        Color c = UIManager.getColor(key);
        return c != null ? c : fallback;
    }
}
