package tiger.examples;

import java.io.File;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import tiger.math.Rgba;
import tiger.render.CompositingMode;
import tiger.render.HeadlessRenderer;
import tiger.render.IsoSurface;
import tiger.render.RenderSettings;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.Volume;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * Every compositing scheme on the bundled engine CT, one PNG each: front-to-back and back-to-front through the
 * industrial-CT preset (the same picture, by two orders), and the maximum, average and minimum intensity
 * projections in grey.
 * <p>
 * Run: {@code ./tiger example schemes [OUT_DIR]} (default {@code results/schemes}).
 */
public final class SchemesExample {
    private SchemesExample() {}

    public static void main(String[] args) throws Exception {
        File dir = new File(args.length > 0 ? args[0] : "results/schemes");
        if (!dir.isDirectory() && !dir.mkdirs()) throw new java.io.IOException("cannot create " + dir);
        Volume engine = Volumes.read(
                Path.of("datasets/engine/engine_256x256x128_uint8.raw.gz"),
                ReadOptions.builder()
                        .raw(256, 256, 128, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                        .build());
        TransferFunction tf = TransferFunctionPresets.industrialCt();
        try (HeadlessRenderer renderer = HeadlessRenderer.open(engine)) {
            for (CompositingMode mode : CompositingMode.values()) {
                // the isosurfaces show the engine's material, and the other schemes ignore them
                RenderSettings.Builder s = RenderSettings.builder(384, 384)
                        .mode(mode)
                        .isoSurfaces(List.of(
                                new IsoSurface(0.35, new Rgba(0.45, 0.6, 0.9, 0.3)),
                                new IsoSurface(0.7, new Rgba(1, 0.85, 0.6, 1))));
                if (!mode.isProjection()) s.transferFunction1D(tf.bake(TransferFunction.DEFAULT_RESOLUTION));
                File out = new File(dir, mode.cliName() + ".png");
                ImageIO.write(renderer.image(s.build()), "png", out);
                System.out.println("wrote " + out);
            }
        }
    }
}
