package tiger.cli;

import java.awt.GraphicsEnvironment;
import java.util.List;
import tiger.render.BrickedVolume;
import tiger.render.OutOfCoreStore;
import tiger.tf.TransferFunctionPresets;
import tiger.ui.ViewerFrame;
import tiger.volume.Volume;

/**
 * {@code ./tiger view [PATH]}: the interactive viewer on a volume (the bundled engine CT when none is given); an
 * OME-Zarr folder or URL streams out of core, through a host cache of {@code --host-budget} and a GPU atlas of {@code
 * --gpu-budget}, unless an option (such as {@code --level N}) reads it whole.
 */
final class ViewCommand implements Command {
    @Override
    public String name() {
        return "view";
    }

    @Override
    public String usage() {
        return "view [PATH | URL | --volume PATH] [raw/slice options] [--host-budget MIB] [--gpu-budget MIB]\n"
                + "           the interactive viewer; an OME-Zarr folder or URL streams out of core (host cache default\n"
                + "           1024 MiB, GPU atlas 1024 MiB), --level N reads that level whole instead";
    }

    @Override
    public int run(Args args) throws Exception {
        List<String> positional = args.positional();
        if (positional.size() > 1) throw new UsageException("one volume at a time, got " + positional);
        String source =
                positional.isEmpty() ? (args.has("volume") ? args.required("volume") : null) : positional.get(0);
        VolumeArgs volume = source == null ? null : VolumeArgs.parse(args, source);
        long hostBudget = args.mebibytes("host-budget", OutOfCoreStore.DEFAULT_HOST_BUDGET_BYTES);
        long gpuBudget = args.mebibytes("gpu-budget", BrickedVolume.DEFAULT_GPU_BUDGET_BYTES);
        boolean streams = volume != null && volume.streams();
        if (!streams && (args.has("host-budget") || args.has("gpu-budget"))) {
            throw new UsageException(
                    "--host-budget and --gpu-budget go with an OME-Zarr folder or URL, which the" + " viewer streams");
        }
        args.rejectUnused();
        if (streams) {
            OutOfCoreStore store = OutOfCoreStore.open(volume.store(), null, hostBudget, gpuBudget);
            store.rangeWarning().ifPresent(w -> System.err.println("tiger view: warning: " + w));
            Volume coarsest = store.readCoarsestLevel();
            requireDisplay();
            ViewerFrame.open(store, coarsest, source, TransferFunctionPresets.middleBand());
            return KEEP_RUNNING;
        }
        Volume read = volume == null ? DemoCommand.engine() : volume.read();
        requireDisplay();
        if (source == null) ViewerFrame.open(read, DemoCommand.DATASET.toString(), DemoCommand.DEMO_TF);
        else ViewerFrame.open(read, source, TransferFunctionPresets.middleBand());
        return KEEP_RUNNING;
    }

    static void requireDisplay() {
        if (GraphicsEnvironment.isHeadless() || System.getenv("DISPLAY") == null) {
            throw new UsageException("the viewer needs a display (run it under X, or xvfb-run -a ./tiger view)");
        }
    }
}
