package tiger.cli;

import java.awt.GraphicsEnvironment;
import java.util.List;
import tiger.tf.TransferFunctionPresets;
import tiger.ui.ViewerFrame;
import tiger.volume.Volume;

/** {@code ./tiger view [PATH]}: the interactive viewer on a volume (the bundled engine CT when none is given). */
final class ViewCommand implements Command {
    @Override
    public String name() {
        return "view";
    }

    @Override
    public String usage() {
        return "view [PATH | URL | --volume PATH] [raw/slice options]   the interactive viewer";
    }

    @Override
    public int run(Args args) throws Exception {
        List<String> positional = args.positional();
        if (positional.size() > 1) throw new UsageException("one volume at a time, got " + positional);
        String source =
                positional.isEmpty() ? (args.has("volume") ? args.required("volume") : null) : positional.get(0);
        Volume volume = source == null
                ? DemoCommand.engine()
                : VolumeArgs.parse(args, source).read();
        args.rejectUnused();
        requireDisplay();
        if (source == null) ViewerFrame.open(volume, DemoCommand.DATASET.toString(), DemoCommand.DEMO_TF);
        else ViewerFrame.open(volume, source, TransferFunctionPresets.middleBand());
        return KEEP_RUNNING;
    }

    static void requireDisplay() {
        if (GraphicsEnvironment.isHeadless() || System.getenv("DISPLAY") == null) {
            throw new UsageException("the viewer needs a display (run it under X, or xvfb-run -a ./tiger view)");
        }
    }
}
