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
import javax.swing.BorderFactory;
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
 *
 * @serial exclude
 */
public class TransferFunctionEditor extends JPanel {
    /** The property fired when {@link #getFile()} changes. */
    public static final String FILE_PROPERTY = "file";
    /** The property fired when {@link #isModified()} changes. */
    public static final String MODIFIED_PROPERTY = "modified";

    private static final String ONE_D = "1d", TWO_D = "2d", FIXED = "fixed";

    private final TransferFunctionModel<TransferFunction> model;
    private final EditHistory<TransferFunction> history;
    private final TransferFunctionModel<TransferFunction1D> model1D = new TransferFunctionModel<>(newOneDimensional());
    private final TransferFunctionModel<TransferFunction2D> model2D =
            new TransferFunctionModel<>(TransferFunction2D.of());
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
    public TransferFunctionEditor() {
        this(newOneDimensional());
    }

    /**
     * An editor of {@code initial}, with an empty undo history and no file; on the EDT.
     * @param initial the TF to start from
     */
    public TransferFunctionEditor(TransferFunction initial) {
        super(new BorderLayout());
        model = new TransferFunctionModel<>(initial);
        history = new EditHistory<>(model);
        saved = initial;
        int shortcut = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        open = Actions.of("Open…", KeyStroke.getKeyStroke(KeyEvent.VK_O, shortcut), this::chooseAndOpen);
        save = Actions.of("Save", KeyStroke.getKeyStroke(KeyEvent.VK_S, shortcut), this::saveToFile);
        saveAs = Actions.of(
                "Save As…",
                KeyStroke.getKeyStroke(KeyEvent.VK_S, shortcut | InputEvent.SHIFT_DOWN_MASK),
                this::chooseAndSave);
        presets.add(preset("New 1D", TransferFunctionEditor::newOneDimensional));
        presets.add(preset("New 2D", TransferFunction2D::of));
        List<TransferFunctionPresets.Preset> named = TransferFunctionPresets.all(dataRange);
        for (int i = 0; i < named.size(); i++) {
            int index = i;
            presets.add(preset(
                    named.get(i).name(),
                    () -> TransferFunctionPresets.all(dataRange).get(index).transferFunction()));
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

    /** {@return the TF being edited; listen here for every edit} */
    public TransferFunctionModel<TransferFunction> getModel() {
        return model;
    }

    /**
     * Shows the volume's histogram behind the 1D curve; see {@link TransferFunctionEditor1D#setHistogram}.
     * @param counts voxels a bin of normalized value, or null for none
     */
    public void setHistogram(long[] counts) {
        editor1D.setHistogram(counts);
    }

    /**
     * Shows the volume's 2D histogram behind the 2D widgets; see {@link TransferFunctionEditor2D#setHistogram}.
     * @param counts voxels a bin of (normalized value, normalized gradient magnitude), or null for none
     */
    public void setHistogram2D(long[][] counts) {
        editor2D.setHistogram(counts);
    }

    /**
     * The data values that normalized 0 and 1 stand for: values are shown in these units, and the CT presets placed
     * by them (so give the volume's range in HU). Until set, {@link TransferFunctionPresets#CT_RANGE}.
     * @param range the data range
     */
    public void setDataRange(ValueRange range) {
        dataRange = Objects.requireNonNull(range, "range");
        editor1D.setDataRange(range);
        editor2D.setDataRange(range);
    }

    /**
     * Opens a TF PNG (with its sidecar if there is one) as a new start: the undo history is cleared.
     * @param png the PNG file
     * @throws IOException naming the file, if the PNG or the sidecar cannot be read or the sidecar is malformed
     */
    public void open(Path png) throws IOException {
        TransferFunction tf = TransferFunctionFiles.open(png);
        model.setValue(tf);
        history.reset();
        setFile(png, tf);
    }

    /**
     * Saves the TF as a PNG baked at {@code resolution} with its sidecar ({@link TransferFunctionFiles#save}).
     * @param png the PNG file
     * @param resolution texels along each axis of the baked image
     * @param depth 8 or 16 bits a channel
     * @throws IOException if the PNG or the sidecar cannot be written
     */
    public void save(Path png, int resolution, PngDepth depth) throws IOException {
        TransferFunctionFiles.save(model.getValue(), png, resolution, depth);
        setFile(png, model.getValue());
    }

    /** {@return the file last opened or saved, or null} */
    public Path getFile() {
        return file;
    }

    /** {@return whether the TF differs from the one last opened or saved} */
    public boolean isModified() {
        return modified;
    }

    /** {@return the action that asks for a TF PNG and opens it} */
    public Action getOpenAction() {
        return open;
    }

    /** {@return the action that saves to the current file, or asks for one as {@link #getSaveAsAction()} does} */
    public Action getSaveAction() {
        return save;
    }

    /** {@return the action that asks for a file and saves the TF there} */
    public Action getSaveAsAction() {
        return saveAs;
    }

    /** {@return the undo action} */
    public Action getUndoAction() {
        return history.undoAction();
    }

    /** {@return the redo action} */
    public Action getRedoAction() {
        return history.redoAction();
    }

    /**
     * {@return "New 1D", "New 2D" and then every {@link TransferFunctionPresets preset}; each replaces the TF as an
     * edit}
     */
    public List<Action> getPresetActions() {
        return List.copyOf(presets);
    }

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

    /**
     * The layout the 1D and 2D editors share: {@code plot} filling {@code part} in a margin, its inspector beneath
     * and {@code tools}, if not null, above.
     */
    static void layOutPart(JPanel part, JComponent tools, JComponent plot, JComponent inspector) {
        part.setLayout(new BorderLayout(0, 6));
        part.setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        if (tools != null) part.add(tools, BorderLayout.NORTH);
        part.add(plot, BorderLayout.CENTER);
        part.add(inspector, BorderLayout.SOUTH);
    }

    private static TransferFunction1D newOneDimensional() {
        return TransferFunction1D.of(
                new ControlPoint(0, new Rgba(0, 0, 0, 0)), new ControlPoint(1, new Rgba(1, 1, 1, 1)));
    }

    // ---- actions ----

    private void chooseAndOpen() {
        files.chooseToOpen(this).ifPresent(png -> {
            try {
                open(png);
            } catch (IOException e) {
                JOptionPane.showMessageDialog(
                        this, e.getMessage(), "Could not open transfer function", JOptionPane.ERROR_MESSAGE);
            }
        });
    }

    private void saveToFile() {
        if (file == null) chooseAndSave();
        else saveReporting(file);
    }

    private void chooseAndSave() {
        files.chooseToSave(this, file).ifPresent(this::saveReporting);
    }

    private void saveReporting(Path png) {
        try {
            save(png, files.resolution(), files.depth());
        } catch (IOException e) {
            JOptionPane.showMessageDialog(
                    this, e.getMessage(), "Could not save transfer function", JOptionPane.ERROR_MESSAGE);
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
        keys.put(
                KeyStroke.getKeyStroke(KeyEvent.VK_Y, shortcut),
                history.redoAction().getValue(Action.NAME));
    }
}
