package tiger.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import tiger.tf.PngDepth;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunctionFiles;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.ValueRange;

/**
 * {@code ./tiger presets}: every preset transfer function written as a 16-bit PNG with its JSON sidecar, ready for
 * {@code render --tf} or to be edited in {@code ./tiger editor}.
 */
final class PresetsCommand implements Command {
    @Override
    public String name() {
        return "presets";
    }

    @Override
    public String usage() {
        return "presets --out DIR [--ct-range LO HI]   write the preset TFs as PNG + JSON";
    }

    @Override
    public int run(Args args) throws Exception {
        Path dir = Path.of(args.required("out"));
        List<String> r = args.values("ct-range", 2, 2);
        ValueRange ct = r == null
                ? TransferFunctionPresets.CT_RANGE
                : new ValueRange(Args.parseDouble("ct-range", r.get(0)), Args.parseDouble("ct-range", r.get(1)));
        args.rejectUnused();
        Files.createDirectories(dir);
        for (TransferFunctionPresets.Preset p : TransferFunctionPresets.all(ct)) {
            String file = p.name()
                            .toLowerCase(Locale.ROOT)
                            .replaceAll("[^a-z0-9]+", "-")
                            .replaceAll("(^-|-$)", "") + ".png";
            Path png = dir.resolve(file);
            TransferFunctionFiles.save(
                    p.transferFunction(), png, TransferFunction.DEFAULT_RESOLUTION, PngDepth.BITS_16);
            System.out.println((p.transferFunction().usesGradient() ? "2D " : "1D ") + png + "  (" + p.name() + ")");
        }
        return 0;
    }
}
