package tiger.ui;

import com.formdev.flatlaf.FlatDarkLaf;
import javax.swing.UIManager;
import javax.swing.UnsupportedLookAndFeelException;

/** Installs the look and feel of Tiger DVR's windows: FlatLaf's dark theme, or the system's if FlatLaf cannot start. */
public final class LookAndFeels {
    private LookAndFeels() {}

    /** Call on the EDT before creating any component. */
    public static void install() {
        if (FlatDarkLaf.setup()) return;
        try {
            UIManager.setLookAndFeel(UIManager.getSystemLookAndFeelClassName());
        } catch (ReflectiveOperationException | UnsupportedLookAndFeelException e) {
            System.err.println(
                    "Tiger DVR: neither FlatLaf nor the system look and feel started, keeping Swing's default: " + e);
        }
    }
}
