package tiger.ui;

import java.awt.BorderLayout;
import java.awt.CardLayout;
import java.awt.Toolkit;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.Supplier;
import javax.swing.Action;
import javax.swing.InputMap;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JPopupMenu;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import tiger.math.Rgba;
import tiger.tf.ControlPoint;
import tiger.tf.FixedTransferFunction;
import tiger.tf.PngDepth;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunction1D;
import tiger.tf.TransferFunction2D;
import tiger.tf.TransferFunctionFiles;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.ValueRange;

/**
 * The whole transfer-function editor, to dock beside a volume view: the 1D or the 2D editor, whichever fits the TF
 * being edited (or a read-only view of a fixed image), under a tool bar to open, save, undo, redo and pick presets.
 *
 * <p>The TF being edited is {@link #getModel()}'s value. A viewer listens there and shows every change; during a
 * drag the model is adjusting, and the drag's last event has the flag cleared:
 * <pre>{@code
 * editor.getModel().addChangeListener(e -> {
 *     TransferFunction tf = editor.getModel().getValue();
 *     TransferFunctionImage table = tf.bake(TransferFunction.DEFAULT_RESOLUTION);
 *     if (tf.usesGradient()) view.setTransferFunction2D(table); else view.setTransferFunction(table);
 * });
 * }</pre>
 * Setting the model's value from outside is an edit that can be undone; {@link #open} starts afresh. The actions
 * (open, save, save as, undo, redo, presets) are public for a host's menus; their shortcuts work whenever the focus
 * is inside the editor. Fires {@value #FILE_PROPERTY} and {@value #MODIFIED_PROPERTY} property changes. EDT only.
 */
public class TransferFunctionEditor extends JPanel {
    public static final String FILE_PROPERTY = "file";
    public static final String MODIFIED_PROPERTY = "modified";

    private static final String ONE_D = "1d", TWO_D = "2d", FIXED = "fixed";

    private final TransferFunctionModel<TransferFunction> model;
    private final EditHistory<TransferFunction> history;
    private final TransferFunctionModel<TransferFunction1D> model1D = new TransferFunctionModel<>(newOneDimensional());
    private final TransferFunctionModel<TransferFunction2D> model2D = new TransferFunctionModel<>(TransferFunction2D.of());
    private final TransferFunctionEditor1D editor1D = new TransferFunctionEditor1D(model1D);
    private final TransferFunctionEditor2D editor2D = new TransferFunctionEditor2D(model2D);
    private final FixedTransferFunctionView fixedView = new FixedTransferFunctionView();
    private final CardLayout cardLayout = new CardLayout();
    private final JPanel cards = new JPanel(cardLayout);
    private final TransferFunctionFileChooser files = new TransferFunctionFileChooser();
    private final Action open, save, saveAs;
    private final List<Action> presets = new ArrayList<>();
    /** Where CT presets are placed: the volume's data range once given. */
    private ValueRange dataRange = TransferFunctionPresets.CT_RANGE;
    private Path file;
    /** The TF as last opened or saved, which {@link #isModified()} compares with. */
    private TransferFunction saved;
    private boolean modified;
    /** True while {@link #showPart} hands the document to a part editor, so that the part does not hand it back. */
    private boolean showing;

    /** An editor of a plain grey ramp. */
    public TransferFunctionEditor() { this(newOneDimensional()); }

    public TransferFunctionEditor(TransferFunction initial) {
        super(new BorderLayout());
        model = new TransferFunctionModel<>(initial);
        history = new EditHistory<>(model);
        saved = initial;
        int shortcut = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        open = Actions.of("Open…", KeyStroke.getKeyStroke(KeyEvent.VK_O, shortcut), this::chooseAndOpen);
        save = Actions.of("Save", KeyStroke.getKeyStroke(KeyEvent.VK_S, shortcut), this::saveToFile);
        saveAs = Actions.of("Save As…", KeyStroke.getKeyStroke(KeyEvent.VK_S, shortcut | InputEvent.SHIFT_DOWN_MASK), this::chooseAndSave);
        presets.add(preset("New 1D", TransferFunctionEditor::newOneDimensional));
        presets.add(preset("New 2D", TransferFunction2D::of));
        List<TransferFunctionPresets.Preset> named = TransferFunctionPresets.all(dataRange);
        for (int i = 0; i < named.size(); i++) {
            int index = i;
            presets.add(preset(named.get(i).name(), () -> TransferFunctionPresets.all(dataRange).get(index).transferFunction()));
        }

        cards.add(editor1D, ONE_D);
        cards.add(editor2D, TWO_D);
        cards.add(fixedView, FIXED);
        add(toolBar(), BorderLayout.NORTH);
        add(cards, BorderLayout.CENTER);
        bindShortcuts();

        model1D.addChangeListener(e -> takeFromPart(model1D));
        model2D.addChangeListener(e -> takeFromPart(model2D));
        model.addChangeListener(e -> documentChanged());
        showPart(initial);
    }

    /** The TF being edited; listen here for every edit. */
    public TransferFunctionModel<TransferFunction> getModel() { return model; }

    /** See {@link TransferFunctionEditor1D#setHistogram}. */
    public void setHistogram(long[] counts) { editor1D.setHistogram(counts); }

    /** See {@link TransferFunctionEditor2D#setHistogram}. */
    public void setHistogram2D(long[][] counts) { editor2D.setHistogram(counts); }

    /**
     * The data values that normalized 0 and 1 stand for: values are shown in these units, and the CT presets placed
     * by them (so give the volume's range in HU). Until set, {@link TransferFunctionPresets#CT_RANGE}.
     */
    public void setDataRange(ValueRange range) {
        dataRange = Objects.requireNonNull(range, "range");
        editor1D.setDataRange(range);
        editor2D.setDataRange(range);
    }

    /** Opens a TF PNG (with its sidecar if there is one) as a new start: the undo history is cleared. */
    public void open(Path png) throws IOException {
        TransferFunction tf = TransferFunctionFiles.open(png);
        model.setValue(tf);
        history.reset();
        setFile(png, tf);
    }

    /** Saves the TF as a PNG baked at {@code resolution} with its sidecar ({@link TransferFunctionFiles#save}). */
    public void save(Path png, int resolution, PngDepth depth) throws IOException {
        TransferFunctionFiles.save(model.getValue(), png, resolution, depth);
        setFile(png, model.getValue());
    }

    /** The file last opened or saved, or null. */
    public Path getFile() { return file; }

    /** Whether the TF differs from the one last opened or saved. */
    public boolean isModified() { return modified; }

    public Action getOpenAction() { return open; }

    /** Saves to the current file, or asks for one as {@link #getSaveAsAction()} does. */
    public Action getSaveAction() { return save; }

    public Action getSaveAsAction() { return saveAs; }

    public Action getUndoAction() { return history.undoAction(); }

    public Action getRedoAction() { return history.redoAction(); }

    /** "New 1D", "New 2D" and then every {@link TransferFunctionPresets preset}; each replaces the TF as an edit. */
    public List<Action> getPresetActions() { return List.copyOf(presets); }

    // ---- the document and its part editors ----

    private void documentChanged() {
        showPart(model.getValue());
        boolean nowModified = !model.getValue().equals(saved);
        if (nowModified != modified) {
            modified = nowModified;
            firePropertyChange(MODIFIED_PROPERTY, !modified, modified);
        }
    }

    /** Hands {@code tf} to the part that edits its kind and shows that part. */
    private void showPart(TransferFunction tf) {
        showing = true;
        try {
            if (tf instanceof TransferFunction1D t) {
                model1D.setValue(t);
                cardLayout.show(cards, ONE_D);
            } else if (tf instanceof TransferFunction2D t) {
                model2D.setValue(t);
                cardLayout.show(cards, TWO_D);
            } else if (tf instanceof FixedTransferFunction t) {
                fixedView.setTransferFunction(t);
                cardLayout.show(cards, FIXED);
            }
        } finally {
            showing = false;
        }
    }

    /** A part's edit, adjusting or not, becomes the document's. */
    private void takeFromPart(TransferFunctionModel<? extends TransferFunction> part) {
        if (!showing) model.setValue(part.getValue(), part.getValueIsAdjusting());
    }

    private void setFile(Path png, TransferFunction tf) {
        Path old = file;
        file = png;
        saved = tf;
        firePropertyChange(FILE_PROPERTY, old, png);
        documentChanged();
    }

    private static TransferFunction1D newOneDimensional() {
        return TransferFunction1D.of(new ControlPoint(0, new Rgba(0, 0, 0, 0)), new ControlPoint(1, new Rgba(1, 1, 1, 1)));
    }

    // ---- actions ----

    private void chooseAndOpen() {
        files.chooseToOpen(this).ifPresent(png -> {
            try {
                open(png);
            } catch (IOException e) {
                JOptionPane.showMessageDialog(this, e.getMessage(), "Could not open transfer function", JOptionPane.ERROR_MESSAGE);
            }
        });
    }

    private void saveToFile() {
        if (file == null) chooseAndSave();
        else saveReporting(file);
    }

    private void chooseAndSave() { files.chooseToSave(this, file).ifPresent(this::saveReporting); }

    private void saveReporting(Path png) {
        try {
            save(png, files.resolution(), files.depth());
        } catch (IOException e) {
            JOptionPane.showMessageDialog(this, e.getMessage(), "Could not save transfer function", JOptionPane.ERROR_MESSAGE);
        }
    }

    private Action preset(String name, Supplier<TransferFunction> tf) {
        return Actions.of(name, null, () -> model.setValue(tf.get()));
    }

    private JToolBar toolBar() {
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        bar.add(open);
        bar.add(save);
        bar.add(saveAs);
        bar.addSeparator();
        bar.add(history.undoAction());
        bar.add(history.redoAction());
        bar.addSeparator();
        JPopupMenu menu = new JPopupMenu();
        for (Action preset : presets) menu.add(preset);
        JButton presetButton = new JButton("Presets ▾");
        presetButton.setName("presets");
        presetButton.addActionListener(e -> menu.show(presetButton, 0, presetButton.getHeight()));
        bar.add(presetButton);
        return bar;
    }

    /** The actions' shortcuts while the focus is anywhere inside the editor, with or without a host menu bar. */
    private void bindShortcuts() {
        InputMap keys = getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT);
        for (Action a : List.of(open, save, saveAs, history.undoAction(), history.redoAction())) {
            String name = (String) a.getValue(Action.NAME);
            keys.put((KeyStroke) a.getValue(Action.ACCELERATOR_KEY), name);
            getActionMap().put(name, a);
        }
        int shortcut = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        keys.put(KeyStroke.getKeyStroke(KeyEvent.VK_Y, shortcut), history.redoAction().getValue(Action.NAME));
    }
}
