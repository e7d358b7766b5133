package tiger.ui;

import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.IOException;
import java.nio.file.Path;
import javax.swing.Action;
import javax.swing.JFrame;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;

/**
 * The stand-alone transfer-function editor, {@code ./tiger editor [TF.png]}: a {@link TransferFunctionEditor} in a
 * window with File, Edit and Presets menus, asking before it closes over unsaved changes.
 *
 * @serial exclude
 */
public class TransferFunctionEditorFrame extends JFrame {
    private static final String TITLE = "Tiger DVR transfer function editor";

    private final TransferFunctionEditor editor = new TransferFunctionEditor();

    /**
     * A frame around a new {@link TransferFunctionEditor}, with its menus, not yet shown; asks before closing with
     * unsaved changes. On the EDT.
     */
    public TransferFunctionEditorFrame() {
        super(TITLE);
        setContentPane(editor);
        setJMenuBar(menuBar());
        setDefaultCloseOperation(DO_NOTHING_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                closeUnlessUnsaved();
            }
        });
        editor.addPropertyChangeListener(TransferFunctionEditor.FILE_PROPERTY, e -> updateTitle());
        editor.addPropertyChangeListener(TransferFunctionEditor.MODIFIED_PROPERTY, e -> updateTitle());
        pack();
        setLocationByPlatform(true);
    }

    /** {@return the editor the frame holds} */
    public TransferFunctionEditor getEditor() {
        return editor;
    }

    /**
     * Opens the optional TF PNG given, reporting a failure in a dialog.
     * @param args nothing, or the path of a TF PNG; more exits with status 2
     */
    public static void main(String[] args) {
        if (args.length > 1) {
            System.err.println("usage: tiger editor [TF.png]");
            System.exit(2);
        }
        SwingUtilities.invokeLater(() -> {
            LookAndFeels.install();
            TransferFunctionEditorFrame frame = new TransferFunctionEditorFrame();
            frame.setVisible(true);
            if (args.length == 1) {
                try {
                    frame.editor.open(Path.of(args[0]));
                } catch (IOException e) {
                    JOptionPane.showMessageDialog(
                            frame, e.getMessage(), "Could not open transfer function", JOptionPane.ERROR_MESSAGE);
                }
            }
        });
    }

    private JMenuBar menuBar() {
        JMenu file = new JMenu("File");
        file.add(editor.getOpenAction());
        file.add(editor.getSaveAction());
        file.add(editor.getSaveAsAction());
        file.addSeparator();
        file.add("Close").addActionListener(e -> closeUnlessUnsaved());
        JMenu edit = new JMenu("Edit");
        edit.add(editor.getUndoAction());
        edit.add(editor.getRedoAction());
        JMenu presets = new JMenu("Presets");
        for (Action preset : editor.getPresetActions()) presets.add(preset);
        JMenuBar bar = new JMenuBar();
        bar.add(file);
        bar.add(edit);
        bar.add(presets);
        return bar;
    }

    private void updateTitle() {
        Path file = editor.getFile();
        setTitle((editor.isModified() ? "• " : "") + (file == null ? "Untitled" : file.getFileName()) + " — " + TITLE);
    }

    private void closeUnlessUnsaved() {
        if (editor.isModified()) {
            int answer = JOptionPane.showConfirmDialog(
                    this,
                    "Save the changes to the transfer function?",
                    "Unsaved changes",
                    JOptionPane.YES_NO_CANCEL_OPTION,
                    JOptionPane.WARNING_MESSAGE);
            if (answer == JOptionPane.CANCEL_OPTION || answer == JOptionPane.CLOSED_OPTION) return;
            if (answer == JOptionPane.YES_OPTION) {
                editor.getSaveAction().actionPerformed(null);
                if (editor.isModified()) return;
            }
        }
        dispose();
    }
}
