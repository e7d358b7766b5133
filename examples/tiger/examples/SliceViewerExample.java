package tiger.examples;

import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import tiger.ui.SliceViewerPanel;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The thesis's Texture3DExample: a volume in a 3D texture, one slice along x, y or z shown in a Swing window and
 * chosen with a {@code FloatSlider}. Here the volume is the Marschner–Lobb test signal, made in code.
 * <p>
 * Run: {@code ./tiger example slice-viewer} (needs a display; {@code ./tiger slice} renders a slice headless).
 */
public final class SliceViewerExample {
    private SliceViewerExample() {}

    public static void main(String[] args) {
        Volume volume = SyntheticVolumes.marschnerLobb(64);
        SwingUtilities.invokeLater(() -> {
            JFrame frame = new JFrame("Tiger DVR - slices of " + volume);
            frame.add(new SliceViewerPanel(volume));
            frame.setSize(640, 700);
            frame.setDefaultCloseOperation(JFrame.EXIT_ON_CLOSE);
            frame.setVisible(true);
        });
    }
}
