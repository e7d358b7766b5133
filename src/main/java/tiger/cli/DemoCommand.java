package tiger.cli;

import tiger.core.Camera;
import tiger.core.Rgba;
import tiger.render.HeadlessRenderer;
import tiger.render.RenderSettings;
import tiger.tf.ControlPoint;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunction1D;
import tiger.volume.Volume;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.ByteOrder;
import java.nio.file.Path;

/**
 * {@code ./tiger demo}: the main job on the bundled engine CT. With a display, the viewer; with none, a rendered
 * PNG and where it was written.
 */
final class DemoCommand implements Command {
    static final Path DATASET = Path.of("datasets/engine/engine_256x256x128_uint8.raw.gz");
    /** For the engine: a faint blue casing (values 0.33 to 0.66) over opaque warm dense parts (0.72 up). */
    static final TransferFunction1D DEMO_TF = TransferFunction1D.of(
            point(0, 0, 0, 0, 0), point(0.33, 0.2, 0.4, 0.8, 0), point(0.45, 0.35, 0.6, 1, 0.012),
            point(0.66, 0.5, 0.7, 1, 0.015), point(0.72, 1, 0.55, 0.2, 0.35), point(1, 1, 1, 0.9, 0.8));
    /** The demo's camera: closer than the contract's default, so the engine fills the picture. */
    static final Camera DEMO_CAMERA = Camera.defaults().withOrbit(40, 25, 2.3);

    private static ControlPoint point(double v, double r, double g, double b, double a) {
        return new ControlPoint(v, new Rgba(r, g, b, a));
    }

    @Override
    public String name() { return "demo"; }

    @Override
    public String usage() { return "demo [--out FILE.png]     the viewer on the bundled engine CT, or with no display a rendered PNG"; }

    static Volume engine() throws tiger.volume.VolumeException {
        return Volumes.read(DATASET, ReadOptions.builder().raw(256, 256, 128, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 1, 1, 1).build());
    }

    @Override
    public int run(Args args) throws Exception {
        File out = new File(args.string("out", "results/demo.png"));
        args.rejectUnused();
        Volume volume = engine();
        if (!GraphicsEnvironment.isHeadless() && System.getenv("DISPLAY") != null) {
            tiger.ui.ViewerFrame.open(volume, DATASET.toString(), DEMO_TF);
            return KEEP_RUNNING;
        }
        RenderSettings settings = RenderSettings.builder(512, 512).camera(DEMO_CAMERA)
                .transferFunction1D(DEMO_TF.bake(TransferFunction.DEFAULT_RESOLUTION)).build();
        try (HeadlessRenderer renderer = HeadlessRenderer.open(volume)) {
            BufferedImage image = renderer.image(settings);
            SliceCommand.write(image, out);
            System.out.println("no display: rendered the engine CT front-to-back with " + renderer.info().describe());
            System.out.println("wrote " + out.getAbsolutePath());
        }
        return 0;
    }
}
