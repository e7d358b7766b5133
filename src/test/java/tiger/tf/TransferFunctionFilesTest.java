package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Rgba;

class TransferFunctionFilesTest {
    @TempDir
    Path dir;

    @Test
    void aSavedOneDimensionalTfReopensExactlyAsEdited() throws IOException {
        TransferFunction1D tf = TransferFunction1D.of(
                new ControlPoint(0.1, new Rgba(0.1, 0.2, 0.3, 0.0)),
                new ControlPoint(1.0 / 3, new Rgba(Math.PI / 4, Math.E / 3, 1, 0.123456789012345)),
                new ControlPoint(0.1, new Rgba(1, 1, 1, 1)));
        Path png = dir.resolve("ramp.png");
        TransferFunctionFiles.save(tf, png, 512, PngDepth.BITS_16);
        assertTrue(Files.exists(dir.resolve("ramp.png.json")));
        assertEquals(tf, TransferFunctionFiles.open(png));
        TransferFunctionImage image = TransferFunctionImage.read(png);
        assertEquals(512, image.width());
        assertEquals(1, image.height());
    }

    @Test
    void aSavedTwoDimensionalTfReopensExactlyAsEdited() throws IOException {
        TransferFunction2D tf = TransferFunction2D.of(
                new RectangleWidget(-0.1, 0.2, 0.7, 1.3, new Rgba(0.5, 0.25, 0.125, 0.7), 0.3),
                new TriangleWidget(0.45, 0.2, 0.9, new Rgba(0.9, 0.8, 0.7, 0.6), 1.0 / 7));
        Path png = dir.resolve("boundaries.png");
        TransferFunctionFiles.save(tf, png, 64, PngDepth.BITS_8);
        assertEquals(tf, TransferFunctionFiles.open(png));
        assertEquals(64, TransferFunctionImage.read(png).height());
    }

    @Test
    void aPngWithoutSidecarOpensAsItsFixedImage() throws IOException {
        TransferFunctionImage table = TransferFunctionPresets.highBand().bake(32, 4);
        Path png = dir.resolve("plain.png");
        TransferFunctionPngWriter.write(table, PngDepth.BITS_16, png);
        FixedTransferFunction fixed = assertInstanceOf(FixedTransferFunction.class, TransferFunctionFiles.open(png));
        assertEquals(TransferFunctionImage.read(png), fixed.image());
        assertFalse(fixed.usesGradient(), "identical rows are a 1D TF");
        assertTrue(new FixedTransferFunction(
                        TransferFunctionPresets.gradientBoundaries().bake(16))
                .usesGradient());
    }

    @Test
    void savingAFixedTfDropsTheSidecarThatWouldContradictIt() throws IOException {
        Path png = dir.resolve("tf.png");
        TransferFunctionFiles.save(TransferFunctionPresets.middleBand(), png, 64, PngDepth.BITS_8);
        TransferFunction fixed =
                new FixedTransferFunction(TransferFunctionPresets.highBand().bake(64));
        TransferFunctionFiles.save(fixed, png, 64, PngDepth.BITS_8);
        assertFalse(Files.exists(TransferFunctionFiles.sidecarOf(png)));
        assertEquals(new FixedTransferFunction(TransferFunctionImage.read(png)), TransferFunctionFiles.open(png));
    }

    @Test
    void aMalformedSidecarIsReportedWithItsFileAndField() throws IOException {
        Path png = dir.resolve("bad.png");
        TransferFunctionFiles.save(TransferFunctionPresets.middleBand(), png, 16, PngDepth.BITS_8);
        Path sidecar = TransferFunctionFiles.sidecarOf(png);
        Files.writeString(sidecar, Files.readString(sidecar).replaceFirst("\"position\"", "\"place\""));
        IOException e = assertThrows(IOException.class, () -> TransferFunctionFiles.open(png));
        assertTrue(e.getMessage().startsWith(sidecar.toString()), e.getMessage());
        assertTrue(e.getMessage().contains("points[0]: \"position\""), e.getMessage());
    }
}
