package tiger.tf;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A TF on disk: the baked PNG that renderers read, and beside it a JSON sidecar {@code NAME.png.json} holding the
 * control points or widgets it was baked from (format in {@link TransferFunctionJson}). The sidecar's name is the
 * PNG's whole name plus {@code .json}, so it cannot be mistaken for the sidecar of another image of the same stem.
 * When both exist the sidecar is the TF and the PNG its picture; a PNG without one opens as a
 * {@link FixedTransferFunction}.
 */
public final class TransferFunctionFiles {
    private TransferFunctionFiles() {}

    /**
     * {@return where the sidecar of {@code png} lies}
     * @param png the TF's PNG
     */
    public static Path sidecarOf(Path png) {
        return png.resolveSibling(png.getFileName() + ".json");
    }

    /**
     * Bakes {@code tf} at {@code resolution} ({@link TransferFunction#bake(int)}) into {@code png} and writes its
     * sidecar. A fixed TF has nothing to put in one, so any old sidecar there is deleted rather than left to
     * contradict the new image.
     * @param tf the TF
     * @param png the PNG to write
     * @param resolution texels per axis
     * @param depth bits per channel
     * @throws IOException if the PNG or the sidecar cannot be written
     */
    public static void save(TransferFunction tf, Path png, int resolution, PngDepth depth) throws IOException {
        TransferFunctionPngWriter.write(tf.bake(resolution), depth, png);
        Path sidecar = sidecarOf(png);
        if (tf instanceof TransferFunction1D t) {
            Files.writeString(sidecar, TransferFunctionJson.write(t), StandardCharsets.UTF_8);
        } else if (tf instanceof TransferFunction2D t) {
            Files.writeString(sidecar, TransferFunctionJson.write(t), StandardCharsets.UTF_8);
        } else {
            Files.deleteIfExists(sidecar);
        }
    }

    /**
     * The TF of {@code png}: from its sidecar when there is one, else the image itself, read only.
     *
     * @param png the TF's PNG
     * @return the TF
     * @throws IOException naming the file, if the PNG or the sidecar cannot be read or the sidecar is malformed
     */
    public static TransferFunction open(Path png) throws IOException {
        Path sidecar = sidecarOf(png);
        if (!Files.exists(sidecar)) return new FixedTransferFunction(TransferFunctionImage.read(png));
        try {
            return TransferFunctionJson.read(Files.readString(sidecar, StandardCharsets.UTF_8));
        } catch (IllegalArgumentException e) {
            throw new IOException(sidecar + ": " + e.getMessage(), e);
        }
    }
}
