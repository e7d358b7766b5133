package tiger.ui;

import java.awt.KeyboardFocusManager;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.util.Set;
import java.util.function.BiConsumer;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.ActionMap;
import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.plaf.ActionMapUIResource;
import javax.swing.plaf.InputMapUIResource;

/**
 * Swing actions made from a name, a shortcut and what they do, and the input set-up the TF editors' UI delegates
 * share: their mouse handler, their key bindings and Ctrl+Tab to leave them.
 */
final class Actions {
    private Actions() {}

    static Action of(String name, KeyStroke accelerator, Runnable run) {
        Action action = new AbstractAction(name) {
            @Override
            public void actionPerformed(ActionEvent e) {
                run.run();
            }
        };
        action.putValue(Action.ACCELERATOR_KEY, accelerator);
        return action;
    }

    /** Binds {@code strokes} in {@code keys} to an action {@code name} in {@code actions} that does {@code run}. */
    static void bind(InputMap keys, ActionMap actions, String name, Runnable run, KeyStroke... strokes) {
        for (KeyStroke stroke : strokes) keys.put(stroke, name);
        actions.put(name, of(name, null, run));
    }

    /**
     * Installs an editor delegate's input on {@code c}: {@code mouse} for presses, drags and moves, the key bindings
     * {@code bindings} makes (in the delegate's own maps, so that uninstalling leaves the component's), active while
     * {@code c} is focused, and Ctrl+Tab and Ctrl+Shift+Tab to move the focus on and back, as Tab and Shift+Tab
     * step through the thumbs or widgets {@code c} edits.
     */
    static void installEditorInput(JComponent c, MouseAdapter mouse, BiConsumer<InputMap, ActionMap> bindings) {
        c.addMouseListener(mouse);
        c.addMouseMotionListener(mouse);
        InputMap keys = new InputMapUIResource();
        ActionMap actions = new ActionMapUIResource();
        bindings.accept(keys, actions);
        SwingUtilities.replaceUIInputMap(c, JComponent.WHEN_FOCUSED, keys);
        SwingUtilities.replaceUIActionMap(c, actions);
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        c.setFocusTraversalKeys(
                KeyboardFocusManager.FORWARD_TRAVERSAL_KEYS, Set.of(KeyStroke.getKeyStroke(KeyEvent.VK_TAB, ctrl)));
        c.setFocusTraversalKeys(
                KeyboardFocusManager.BACKWARD_TRAVERSAL_KEYS,
                Set.of(KeyStroke.getKeyStroke(KeyEvent.VK_TAB, ctrl | InputEvent.SHIFT_DOWN_MASK)));
    }

    /** Undoes {@link #installEditorInput}: {@code c} inherits its focus traversal keys again. */
    static void uninstallEditorInput(JComponent c, MouseAdapter mouse) {
        c.removeMouseListener(mouse);
        c.removeMouseMotionListener(mouse);
        SwingUtilities.replaceUIInputMap(c, JComponent.WHEN_FOCUSED, null);
        SwingUtilities.replaceUIActionMap(c, null);
        c.setFocusTraversalKeys(KeyboardFocusManager.FORWARD_TRAVERSAL_KEYS, null);
        c.setFocusTraversalKeys(KeyboardFocusManager.BACKWARD_TRAVERSAL_KEYS, null);
    }
}
