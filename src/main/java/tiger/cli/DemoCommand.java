package tiger.cli;

import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.ByteOrder;
import java.nio.file.Path;
import tiger.math.Camera;
import tiger.render.HeadlessRenderer;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunction1D;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.Volume;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * {@code ./tiger demo}: the main job on the bundled engine CT. With a display, the viewer; with none, a rendered
 * PNG and where it was written.
 */
final class DemoCommand implements Command {
    static final Path DATASET = Path.of("datasets/engine/engine_256x256x128_uint8.raw.gz");
    static final TransferFunction1D DEMO_TF = TransferFunctionPresets.industrialCt();
    /** The demo's camera: closer than the contract's default, so the engine fills the picture. */
    static final Camera DEMO_CAMERA = Camera.defaults().withOrbit(40, 25, 2.3);

    @Override
    public String name() {
        return "demo";
    }

    @Override
    public String usage() {
        return "demo [--out FILE.png]     the viewer on the bundled engine CT, or with no display a rendered PNG";
    }

    static Volume engine() throws tiger.volume.VolumeException {
        return Volumes.read(
                DATASET,
                ReadOptions.builder()
                        .raw(256, 256, 128, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                        .build());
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
        RenderSettings settings = RenderSettings.builder(512, 512)
                .camera(DEMO_CAMERA)
                .shading(Shading.DEFAULT)
                .transferFunction1D(DEMO_TF.bake(TransferFunction.DEFAULT_RESOLUTION))
                .build();
        try (HeadlessRenderer renderer = HeadlessRenderer.open(volume)) {
            BufferedImage image = renderer.image(settings);
            SliceCommand.write(image, out);
            System.out.println("no display: rendered the engine CT front-to-back with "
                    + renderer.info().describe());
            System.out.println("wrote " + out.getAbsolutePath());
        }
        return 0;
    }
}
