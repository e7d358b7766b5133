package tiger.examples;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.ByteOrder;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import tiger.core.OffscreenContext;
import tiger.math.Mat4;
import tiger.math.Vec3;
import tiger.render.OpaqueGeometry;
import tiger.render.RenderSettings;
import tiger.render.VolumeRenderer;
import tiger.render.VolumeTexture;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.Volume;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * An opaque mesh inside a volume (docs/rendering.md section 8): the colour-faced cube drawn into the bundled engine
 * CT with the frame's camera, so that each ray ends at the cube and the engine composites over its colours. Where
 * the cube is in front of the metal it shows plainly; where metal lies in front of it, the metal covers it.
 * <p>
 * Run: {@code ./tiger example geometry [OUT.png]} (default {@code results/geometry.png}).
 */
public final class GeometryExample {
    /** The cube: its half-sizes, and its centre in the engine's box. */
    static final Vec3 CUBE_HALF = new Vec3(0.12, 0.12, 0.12), CUBE_CENTRE = new Vec3(0.05, 0.02, 0.08);
    /** The image's width and height in pixels. */
    static final int SIZE = 384;

    private GeometryExample() {}

    public static void main(String[] args) throws Exception {
        File out = new File(args.length > 0 ? args[0] : "results/geometry.png");
        File dir = out.getAbsoluteFile().getParentFile();
        if (!dir.isDirectory() && !dir.mkdirs()) throw new java.io.IOException("cannot create " + dir);
        ImageIO.write(render(engine(), settings()), "png", out);
        System.out.println("wrote " + out);
    }

    /** {@return the bundled engine CT} */
    static Volume engine() throws Exception {
        return Volumes.read(
                Path.of("datasets/engine/engine_256x256x128_uint8.raw.gz"),
                ReadOptions.builder()
                        .raw(256, 256, 128, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                        .build());
    }

    /** {@return the example's settings: the industrial-CT preset from the default camera} */
    static RenderSettings settings() {
        return RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(TransferFunctionPresets.industrialCt().bake(TransferFunction.DEFAULT_RESOLUTION))
                .build();
    }

    /** {@return {@code volume} with the colour cube inside it, rendered with {@code s} in a context of its own} */
    static BufferedImage render(Volume volume, RenderSettings s) {
        try (OffscreenContext context = OffscreenContext.create()) {
            return context.call(gl -> {
                VolumeTexture texture = new VolumeTexture(volume);
                OpaqueGeometry geometry = new OpaqueGeometry();
                ColourCubeMesh cube = new ColourCubeMesh(CUBE_CENTRE, CUBE_HALF);
                VolumeRenderer renderer = null;
                try {
                    texture.upload(gl);
                    renderer = new VolumeRenderer(gl, texture);
                    // the meshes first, with the frame's camera, size and model matrix; then the rays end there
                    geometry.draw(gl, s, Mat4.identity(), cube);
                    renderer.setGeometry(geometry);
                    renderer.render(gl, s);
                    return renderer.image(gl);
                } finally {
                    if (renderer != null) renderer.dispose(gl);
                    cube.dispose(gl);
                    geometry.dispose(gl);
                    texture.dispose(gl);
                }
            });
        }
    }
}
