package tiger.ui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.util.function.Consumer;
import java.util.function.Function;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JColorChooser;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.colorchooser.AbstractColorChooserPanel;
import tiger.math.Rgba;
import tiger.tf.TransferFunction;

/**
 * A modal dialog choosing a straight colour and an opacity: a {@link JColorChooser} for the colour, a
 * {@link FloatSlider} for the opacity (the chooser's own alpha controls are off, so there is one), a hex field to
 * type a colour, and a swatch of the result. Each change shows in the edited TF while the dialog is open, so the
 * volume shows it at once.
 */
final class RgbaChooser {
    private final JDialog dialog;
    private final JColorChooser chooser;
    private final FloatSlider opacity;
    private final JTextField hex = new JTextField(7);
    private final SwatchIcon swatch;
    private final JLabel swatchLabel;
    private final Consumer<Rgba> preview;
    private Rgba chosen;

    private RgbaChooser(Component parent, String title, Rgba initial, Consumer<Rgba> preview) {
        this.preview = preview;
        Window owner = parent == null ? null : SwingUtilities.getWindowAncestor(parent);
        dialog = new JDialog(owner, title, JDialog.DEFAULT_MODALITY_TYPE);
        dialog.setDefaultCloseOperation(JDialog.DISPOSE_ON_CLOSE);
        chooser = new JColorChooser(RgbaColors.opaque(initial));
        chooser.setName("colour");
        chooser.setPreviewPanel(new JPanel());
        for (AbstractColorChooserPanel panel : chooser.getChooserPanels())
            panel.setColorTransparencySelectionEnabled(false);
        opacity = new FloatSlider(0, 1, initial.a());
        opacity.setName("opacity");
        opacity.setFractionDigits(3);
        swatch = new SwatchIcon(56, 24, initial);
        swatchLabel = new JLabel(swatch);
        hex.setName("hex");
        hex.setText(hexOf(chooser.getColor()));

        chooser.getSelectionModel().addChangeListener(e -> {
            hex.setText(hexOf(chooser.getColor()));
            changed();
        });
        opacity.addChangeListener(e -> changed());
        hex.addActionListener(e -> typedHex());

        JButton ok = new JButton("OK");
        ok.addActionListener(e -> {
            typedHex();
            chosen = current();
            dialog.dispose();
        });
        JButton cancel = new JButton("Cancel");
        cancel.addActionListener(e -> dialog.dispose());
        dialog.getRootPane().setDefaultButton(ok);
        dialog.getRootPane()
                .registerKeyboardAction(
                        e -> dialog.dispose(),
                        KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0),
                        JComponent.WHEN_IN_FOCUSED_WINDOW);

        JPanel controls = new JPanel(new GridBagLayout());
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(4, 4, 4, 4);
        c.anchor = GridBagConstraints.WEST;
        controls.add(swatchLabel, c);
        controls.add(new JLabel("Opacity"), c);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        controls.add(opacity, c);
        c.fill = GridBagConstraints.NONE;
        c.weightx = 0;
        controls.add(new JLabel("Hex"), c);
        controls.add(hex, c);

        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(cancel);
        buttons.add(ok);
        JPanel south = new JPanel(new BorderLayout());
        south.add(controls, BorderLayout.CENTER);
        south.add(buttons, BorderLayout.SOUTH);

        JPanel content = new JPanel(new BorderLayout());
        content.setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        content.add(chooser, BorderLayout.CENTER);
        content.add(south, BorderLayout.SOUTH);
        dialog.setContentPane(content);
        dialog.pack();
        dialog.setLocationRelativeTo(parent);
    }

    /**
     * Edits one colour of the TF in {@code model} in the dialog, as one edit: the model adjusts while the dialog is
     * open, showing each change, and ends on the colour chosen with OK, or on the old TF if the dialog is
     * cancelled. Returns when the dialog has closed.
     *
     * @param withColour the TF with the edited colour replaced by the given one
     */
    static <T extends TransferFunction> void edit(
            Component parent,
            String title,
            TransferFunctionModel<T> model,
            Rgba initial,
            Function<Rgba, T> withColour) {
        T start = model.getValue();
        model.setValueIsAdjusting(true);
        try {
            RgbaChooser chooser = new RgbaChooser(parent, title, initial, c -> model.setValue(withColour.apply(c)));
            chooser.dialog.setVisible(true);
            model.setValue(chooser.chosen != null ? withColour.apply(chooser.chosen) : start);
        } finally {
            model.setValueIsAdjusting(false);
        }
    }

    private Rgba current() {
        return RgbaColors.of(chooser.getColor(), opacity.getValue());
    }

    private void changed() {
        Rgba colour = current();
        swatch.setColour(colour);
        swatchLabel.repaint();
        preview.accept(colour);
    }

    /** Takes a typed {@code #rrggbb} (the # optional); anything else puts the chooser's colour back. */
    private void typedHex() {
        String text = hex.getText().trim();
        if (text.startsWith("#")) text = text.substring(1);
        if (text.matches("[0-9a-fA-F]{6}")) chooser.setColor(new Color(Integer.parseInt(text, 16)));
        else hex.setText(hexOf(chooser.getColor()));
    }

    private static String hexOf(Color c) {
        return String.format("#%06x", c.getRGB() & 0xFFFFFF);
    }
}
