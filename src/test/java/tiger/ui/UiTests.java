package tiger.ui;

import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.awt.Component;
import java.awt.Container;
import java.awt.GraphicsEnvironment;
import org.assertj.swing.edt.GuiActionRunner;

/** What the UI tests share: they need a display (run them under {@code xvfb-run -a}) and FlatLaf, as users get. */
final class UiTests {
    private static boolean installed;

    private UiTests() {}

    /** Skips the test, saying why, when there is no display; otherwise installs the look and feel once. */
    static void assumeDisplay() {
        assumeFalse(GraphicsEnvironment.isHeadless(), "needs a display: run the UI tests under xvfb-run -a");
        if (!installed) {
            GuiActionRunner.execute(LookAndFeels::install);
            installed = true;
        }
    }

    /** The first component of {@code type} inside {@code root}, depth first. */
    static <T extends Component> T find(Container root, Class<T> type) {
        return InputScript.find(root, type);
    }

    /** The first component named {@code name} inside {@code root}, depth first, or null. */
    static Component findNamed(Container root, String name) {
        return InputScript.find(root, Component.class, c -> name.equals(c.getName()));
    }
}
