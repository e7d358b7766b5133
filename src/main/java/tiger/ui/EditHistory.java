package tiger.ui;

import java.awt.Toolkit;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import javax.swing.Action;
import javax.swing.KeyStroke;
import javax.swing.undo.AbstractUndoableEdit;
import javax.swing.undo.UndoManager;
import tiger.tf.TransferFunction;

/**
 * Undo and redo for a {@link TransferFunctionModel}: every finished change — one that leaves the model not
 * adjusting — becomes one edit from the previous finished value, so a drag undoes in one step however many values
 * it passed through. The undo and redo {@link Action}s enable themselves as edits allow. EDT only.
 *
 * @param <T> the kind of TF the model holds
 */
public final class EditHistory<T extends TransferFunction> {
    private final TransferFunctionModel<T> model;
    private final UndoManager edits = new UndoManager();
    private final Action undo, redo;
    /** The value the next edit starts from: the model's value when it last stopped adjusting. */
    private T committed;

    /**
     * Records every finished edit of {@code model} from now on; undo stops at its current value.
     * @param model the model whose edits are recorded
     */
    public EditHistory(TransferFunctionModel<T> model) {
        this.model = model;
        committed = model.getValue();
        int shortcut = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        undo = Actions.of("Undo", KeyStroke.getKeyStroke(KeyEvent.VK_Z, shortcut), edits::undo);
        redo = Actions.of(
                "Redo", KeyStroke.getKeyStroke(KeyEvent.VK_Z, shortcut | InputEvent.SHIFT_DOWN_MASK), edits::redo);
        model.addChangeListener(e -> record());
        updateActions();
    }

    /** {@return the action that undoes the last edit (menu shortcut key with Z), enabled while there is one} */
    public Action undoAction() {
        return undo;
    }

    /**
     * {@return the action that redoes the last undone edit (menu shortcut key with Shift Z), enabled while there is
     * one}
     */
    public Action redoAction() {
        return redo;
    }

    /** Forgets every edit, so that the model's current value is where undo stops (a newly opened file). */
    public void reset() {
        edits.discardAllEdits();
        committed = model.getValue();
        updateActions();
    }

    private void record() {
        if (model.getValueIsAdjusting() || model.getValue().equals(committed)) return;
        edits.addEdit(new Change(committed, model.getValue()));
        committed = model.getValue();
        updateActions();
    }

    /** Sets the model back or forth without recording it: {@code committed} moves first, so the change is no edit. */
    private void restore(T value) {
        committed = value;
        model.setValue(value);
        updateActions();
    }

    private void updateActions() {
        undo.setEnabled(edits.canUndo());
        redo.setEnabled(edits.canRedo());
    }

    private final class Change extends AbstractUndoableEdit {
        private final T before, after;

        Change(T before, T after) {
            this.before = before;
            this.after = after;
        }

        @Override
        public void undo() {
            super.undo();
            restore(before);
        }

        @Override
        public void redo() {
            super.redo();
            restore(after);
        }
    }
}
