package tiger.ui;

import java.awt.Component;
import java.awt.Container;
import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Toolkit;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.util.concurrent.locks.LockSupport;
import java.util.function.Predicate;
import javax.swing.AbstractButton;

/**
 * Scripted mouse gestures for a {@link ViewerFrame}, posted to the system event queue at a fixed rate as a
 * person's would arrive, so that they reach the real listeners through the real queue: an orbit drag on the 3D view
 * and a thumb drag on the 1D transfer-function editor. For benchmarks and demos; call the gestures off the EDT.
 */
public final class InputScript {
    private InputScript() {}

    /**
     * {@return the component of {@code viewer}'s 3D view that takes the mouse}
     * @param viewer the viewer
     */
    public static Component viewSurface(ViewerFrame viewer) {
        return viewer.volumeView().framePanel();
    }

    /**
     * {@return the 1D editor's gradient slider in {@code viewer}; on the EDT}
     * @param viewer the viewer
     * @throws IllegalStateException when the editor shows no 1D slider
     */
    public static Component slider(ViewerFrame viewer) {
        return slider1D(viewer);
    }

    /**
     * {@return where a person grabs thumb {@code index} of {@code viewer}'s 1D editor, in the slider's coordinates; on
     * the EDT}
     * @param viewer the viewer
     * @param index the thumb's index in the TF's list
     * @throws IllegalStateException when the editor shows no 1D slider
     */
    public static Point thumbPoint(ViewerFrame viewer, int index) {
        return slider1D(viewer).getUI().thumbPoint(index);
    }

    private static GradientSlider slider1D(ViewerFrame viewer) {
        GradientSlider s = find(viewer.editor(), GradientSlider.class);
        if (s == null) throw new IllegalStateException("the viewer's editor has no 1D slider");
        return s;
    }

    /**
     * A left-button drag on {@code target}: a press at {@code from}, {@code events} moves of {@code (dx, dy)}
     * pixels each, {@code hz} per second, and a release; posted to the event queue, so call it off the EDT.
     * @param target the component dragged on
     * @param from the press, in {@code target}'s coordinates
     * @param dx the step along x of each move, in pixels
     * @param dy the step along y of each move, in pixels
     * @param events how many moves
     * @param hz moves per second
     * @return the {@link System#nanoTime} at which each move was posted
     */
    public static long[] drag(Component target, Point from, int dx, int dy, int events, double hz) {
        EventQueue queue = Toolkit.getDefaultToolkit().getSystemEventQueue();
        queue.postEvent(mouse(
                target, MouseEvent.MOUSE_PRESSED, InputEvent.BUTTON1_DOWN_MASK, from.x, from.y, MouseEvent.BUTTON1));
        long[] posted = new long[events];
        long start = System.nanoTime(), period = Math.round(1e9 / hz);
        for (int i = 0; i < events; i++) {
            long due = start + (i + 1) * period;
            for (long wait; (wait = due - System.nanoTime()) > 0; ) LockSupport.parkNanos(wait);
            posted[i] = System.nanoTime();
            queue.postEvent(mouse(
                    target,
                    MouseEvent.MOUSE_DRAGGED,
                    InputEvent.BUTTON1_DOWN_MASK,
                    from.x + (i + 1) * dx,
                    from.y + (i + 1) * dy,
                    MouseEvent.NOBUTTON));
        }
        queue.postEvent(mouse(
                target, MouseEvent.MOUSE_RELEASED, 0, from.x + events * dx, from.y + events * dy, MouseEvent.BUTTON1));
        return posted;
    }

    private static MouseEvent mouse(Component target, int id, int modifiers, int x, int y, int button) {
        return new MouseEvent(target, id, System.currentTimeMillis(), modifiers, x, y, 1, false, button);
    }

    /**
     * Clicks {@code viewer}'s toggle named {@code name} (as {@code "shading"}) if it is not in state {@code selected},
     * as a person would; on the EDT.
     * @param viewer the viewer
     * @param name the toggle's component name
     * @param selected the state it is left in
     * @throws IllegalStateException when the viewer has no such toggle
     */
    public static void setToggle(ViewerFrame viewer, String name, boolean selected) {
        AbstractButton toggle = find(viewer.getContentPane(), AbstractButton.class, b -> name.equals(b.getName()));
        if (toggle == null) throw new IllegalStateException("the viewer has no toggle named '" + name + "'");
        if (toggle.isSelected() != selected) toggle.doClick();
    }

    /** The first component of {@code type} inside {@code root}, depth first, or null. */
    static <T extends Component> T find(Container root, Class<T> type) {
        return find(root, type, c -> true);
    }

    /** The first component of {@code type} inside {@code root} that {@code which} accepts, depth first, or null. */
    static <T extends Component> T find(Container root, Class<T> type, Predicate<? super T> which) {
        for (Component c : root.getComponents()) {
            if (type.isInstance(c) && which.test(type.cast(c))) return type.cast(c);
            if (c instanceof Container inner) {
                T found = find(inner, type, which);
                if (found != null) return found;
            }
        }
        return null;
    }
}
