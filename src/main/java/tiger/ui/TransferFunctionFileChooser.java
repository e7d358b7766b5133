package tiger.ui;

import java.awt.Component;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JRadioButton;
import javax.swing.filechooser.FileNameExtensionFilter;
import tiger.tf.PngDepth;
import tiger.tf.TransferFunction;

/**
 * The editor's file dialogs, over PNG files. Saving shows, beside the files, the resolution and the bits per
 * channel to bake the PNG with; the choice stays for the next save.
 */
final class TransferFunctionFileChooser {
    private static final Integer[] RESOLUTIONS = {64, 128, 256, 512, 1024, 2048, 4096};

    private final JFileChooser chooser = new JFileChooser();
    private final JComboBox<Integer> resolution = new JComboBox<>(RESOLUTIONS);
    private final JRadioButton eightBit = new JRadioButton("8 bits per channel", true);
    private final JRadioButton sixteenBit = new JRadioButton("16 bits (fine opacity)");
    private final JPanel saveOptions = new JPanel(new GridBagLayout());

    TransferFunctionFileChooser() {
        chooser.setFileFilter(new FileNameExtensionFilter("Transfer functions (PNG)", "png"));
        resolution.setName("resolution");
        resolution.setSelectedItem(TransferFunction.DEFAULT_RESOLUTION);
        resolution.setToolTipText("Texels across the value axis (and up the gradient axis of a 2D TF)");
        ButtonGroup depth = new ButtonGroup();
        depth.add(eightBit);
        depth.add(sixteenBit);
        saveOptions.setBorder(BorderFactory.createTitledBorder("Bake as"));
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = 0;
        c.anchor = GridBagConstraints.WEST;
        c.insets = new Insets(2, 6, 2, 6);
        saveOptions.add(new JLabel("Resolution"), c);
        saveOptions.add(resolution, c);
        saveOptions.add(eightBit, c);
        saveOptions.add(sixteenBit, c);
    }

    Optional<Path> chooseToOpen(Component parent) {
        chooser.setAccessory(null);
        chooser.setDialogTitle("Open transfer function");
        return chooser.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION
                ? Optional.of(chooser.getSelectedFile().toPath())
                : Optional.empty();
    }

    /** Asks where to save, adding {@code .png} if the name lacks it and asking before replacing a file. */
    Optional<Path> chooseToSave(Component parent, Path suggestion) {
        chooser.setAccessory(saveOptions);
        chooser.setDialogTitle("Save transfer function");
        if (suggestion != null) chooser.setSelectedFile(suggestion.toFile());
        if (chooser.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) return Optional.empty();
        Path chosen = chooser.getSelectedFile().toPath();
        if (!chosen.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")) {
            chosen = chosen.resolveSibling(chosen.getFileName() + ".png");
        }
        if (Files.exists(chosen)
                && JOptionPane.showConfirmDialog(
                                parent,
                                chosen.getFileName() + " exists. Replace it and its sidecar?",
                                "Replace file",
                                JOptionPane.OK_CANCEL_OPTION,
                                JOptionPane.WARNING_MESSAGE)
                        != JOptionPane.OK_OPTION) {
            return Optional.empty();
        }
        return Optional.of(chosen);
    }

    int resolution() {
        return (Integer) resolution.getSelectedItem();
    }

    PngDepth depth() {
        return sixteenBit.isSelected() ? PngDepth.BITS_16 : PngDepth.BITS_8;
    }
}
