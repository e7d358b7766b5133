package tiger.ui;

import java.awt.event.ActionEvent;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.ActionMap;
import javax.swing.InputMap;
import javax.swing.KeyStroke;

/** Swing actions made from a name, a shortcut and what they do, and the key bindings the TF editors share. */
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
}
