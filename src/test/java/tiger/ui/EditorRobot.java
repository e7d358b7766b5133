package tiger.ui;

import java.awt.Component;
import java.awt.Dialog;
import java.awt.Dimension;
import java.awt.Point;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.io.File;
import java.util.Arrays;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.stream.Collectors;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.MouseButton;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JFileChooserFixture;
import org.assertj.swing.timing.Condition;
import org.assertj.swing.timing.Pause;
import tiger.tf.TransferFunction;

/**
 * A person at the editor window: an AssertJ Swing robot over a {@link TransferFunctionEditorFrame}, with the few
 * gestures the UI tests repeat. Reads of Swing state go through the EDT.
 */
final class EditorRobot implements AutoCloseable {
    final Robot robot = BasicRobot.robotWithNewAwtHierarchy();
    final FrameFixture window;
    final TransferFunctionEditorFrame frame;

    EditorRobot(TransferFunction start) {
        frame = GuiActionRunner.execute(() -> {
            TransferFunctionEditorFrame f = new TransferFunctionEditorFrame();
            f.getEditor().getModel().setValue(start);
            return f;
        });
        window = new FrameFixture(robot, frame);
        window.show(new Dimension(860, 460));
    }

    static <T> T onEdt(Callable<T> query) {
        return GuiActionRunner.execute(query);
    }

    TransferFunction value() {
        return onEdt(() -> frame.getEditor().getModel().getValue());
    }

    void click(Component c, Point p) {
        robot.click(c, p);
    }

    void doubleClick(Component c, Point p) {
        robot.click(c, p, MouseButton.LEFT_BUTTON, 2);
    }

    /**
     * Presses at {@code from}, moves there in a few steps as a hand would, and releases at {@code to}; returns once
     * {@code c}'s own listeners have handled the release (under Xvfb the event can arrive after the robot's wait
     * for an idle event queue, and a test then saw the drag half done).
     */
    void drag(Component c, Point from, Point to) {
        AtomicBoolean released = new AtomicBoolean();
        MouseAdapter watch = new MouseAdapter() { // added last, so it hears the release after c's own listeners
                    @Override
                    public void mouseReleased(MouseEvent e) {
                        released.set(true);
                    }
                };
        onEdt(() -> {
            c.addMouseListener(watch);
            return null;
        });
        try {
            robot.pressMouse(c, from);
            for (int step = 1; step <= 4; step++) {
                robot.moveMouse(c, new Point(from.x + (to.x - from.x) * step / 4, from.y + (to.y - from.y) * step / 4));
            }
            robot.releaseMouse(MouseButton.LEFT_BUTTON);
            Pause.pause(
                    new Condition("the release to reach " + c.getName()) {
                        @Override
                        public boolean test() {
                            return released.get();
                        }
                    },
                    10_000);
        } finally {
            onEdt(() -> {
                c.removeMouseListener(watch);
                return null;
            });
        }
    }

    /** Ctrl+Z, the undo shortcut. */
    void undo() {
        robot.pressKey(KeyEvent.VK_CONTROL);
        robot.pressAndReleaseKey(KeyEvent.VK_Z);
        robot.releaseKey(KeyEvent.VK_CONTROL);
    }

    void key(int code) {
        robot.pressAndReleaseKeys(code);
    }

    /**
     * File ▸ Open…, then the file chooser: {@code file}'s whole path typed in. (Choosing the folder and then the file
     * raced the chooser's background listing of the folder, which can clear the selection before approval.)
     */
    void open(File file) {
        window.menuItemWithPath("File", "Open…").click();
        choose(window.fileChooser(), file);
        awaitFile(file, "open");
    }

    /** File ▸ Save As…, then the file chooser: {@code file}'s whole path typed in, the default resolution and depth kept. */
    void saveAs(File file) {
        window.menuItemWithPath("File", "Save As…").click();
        choose(window.fileChooser(), file);
        awaitFile(file, "save");
    }

    /**
     * Types {@code file}'s path and approves, again while the dialog stays open: on a loaded machine the chooser's
     * late folder listing can clear the typed name, or the click land before the button is laid out, and the
     * approval is then ignored (CI saw the editor never open the file).
     */
    private static void choose(JFileChooserFixture chooser, File file) {
        for (int attempt = 1; ; attempt++) {
            chooser.fileNameTextBox().setText(file.getAbsolutePath());
            chooser.approve();
            long deadline = System.nanoTime() + 3_000_000_000L;
            while (onEdt(chooser.target()::isShowing) && System.nanoTime() < deadline) {
                Pause.pause(50);
            }
            if (!onEdt(chooser.target()::isShowing)) return;
            if (attempt == 3) {
                throw new AssertionError("the file chooser stayed open after three approvals of " + file
                        + "; its name box holds \"" + chooser.fileNameTextBox().text() + "\"");
            }
        }
    }

    /** Waits for the editor to have opened or saved {@code file}, as the dialog closes before that happens. */
    private void awaitFile(File file, String what) {
        Pause.pause(
                new Condition("the editor to " + what + " " + file) {
                    @Override
                    public boolean test() {
                        return file.toPath()
                                .equals(onEdt(() -> frame.getEditor().getFile()));
                    }

                    @Override
                    protected String descriptionAddendum() {
                        return "; windows showing: " + onEdt(EditorRobot::showingWindows);
                    }
                },
                10_000);
    }

    /** The titles of the windows on screen, so a timed-out wait names the dialog (an error, say) in the way. */
    private static String showingWindows() {
        return Arrays.stream(Window.getWindows())
                .filter(Window::isShowing)
                .map(w -> w instanceof Dialog d
                        ? "dialog \"" + d.getTitle() + "\""
                        : w.getClass().getSimpleName())
                .collect(Collectors.joining(", "));
    }

    @Override
    public void close() {
        window.cleanUp();
    }
}
