package tiger.cli;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import javax.imageio.ImageIO;
import tiger.core.OffscreenContext;
import tiger.render.SliceAxis;
import tiger.render.SliceEffect;
import tiger.render.VolumeTexture;
import tiger.volume.Volume;

/** {@code ./tiger slice}: one slice as stored, drawn on the GPU, written as 8-bit grey {@code round(255·v)}. */
final class SliceCommand implements Command {
    @Override
    public String name() {
        return "slice";
    }

    @Override
    public String usage() {
        return "slice --volume PATH [raw/slice options] --axis x|y|z --index N --out FILE.png";
    }

    @Override
    public int run(Args args) throws Exception {
        VolumeArgs source = VolumeArgs.parse(args);
        SliceAxis axis = SliceAxis.parse(args.required("axis"));
        int index = Args.parseInt("index", args.required("index"));
        File out = new File(args.required("out"));
        args.rejectUnused();
        Volume volume = source.read();
        int n = axis == SliceAxis.X ? volume.nx() : axis == SliceAxis.Y ? volume.ny() : volume.nz();
        if (index < 0 || index >= n)
            throw new UsageException("--index " + index + " outside 0.." + (n - 1) + " along " + axis);
        BufferedImage image;
        try (OffscreenContext gl = OffscreenContext.create()) {
            image = gl.call(g -> {
                VolumeTexture texture = new VolumeTexture(volume);
                SliceEffect slice = null;
                try {
                    texture.upload(g);
                    slice = new SliceEffect(g, texture);
                    slice.setSlice(g, axis, index);
                    slice.render(g);
                    return slice.image(g);
                } finally {
                    if (slice != null) slice.dispose(g);
                    texture.dispose(g);
                }
            });
        }
        write(image, out);
        System.out.println("wrote " + out + " (" + image.getWidth() + "x" + image.getHeight() + ")");
        return 0;
    }

    static void write(BufferedImage image, File out) throws IOException {
        File dir = out.getAbsoluteFile().getParentFile();
        if (dir != null && !dir.isDirectory() && !dir.mkdirs()) throw new IOException("cannot create folder " + dir);
        if (!ImageIO.write(image, "png", out)) throw new IOException("no PNG writer for " + out);
    }
}
