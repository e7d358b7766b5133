package tiger.examples;

import java.nio.file.Path;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import tiger.tf.TransferFunctionPresets;
import tiger.ui.VolumeView;
import tiger.volume.Volume;
import tiger.volume.io.Volumes;

/**
 * A complete application that embeds a volume view: read a volume, give it a transfer function, put the component
 * in a window. Drag to orbit, wheel to zoom, right-drag to pan, double-click to reset.
 * <p>
 * Run: {@code ./tiger example embedding [VOLUME]} (default: the VTK head MRI bundled in datasets/headmr).
 */
public final class EmbeddingExample {
    private EmbeddingExample() {}

    public static void main(String[] args) throws Exception {
        Path file = Path.of(args.length > 0 ? args[0] : "datasets/headmr/HeadMRVolume.mhd");
        Volume volume = Volumes.read(file);
        SwingUtilities.invokeLater(() -> {
            JFrame frame = new JFrame("My application - " + file.getFileName());
            frame.add(
                    new VolumeView(volume, TransferFunctionPresets.middleBand().bake(256)));
            frame.pack();
            frame.setDefaultCloseOperation(JFrame.EXIT_ON_CLOSE);
            frame.setVisible(true);
        });
    }
}
