package tiger.cli;

import java.util.List;
import tiger.ui.TransferFunctionEditorFrame;

/** {@code ./tiger editor [TF.png]}: the transfer-function editor on its own. */
final class EditorCommand implements Command {
    @Override
    public String name() {
        return "editor";
    }

    @Override
    public String usage() {
        return "editor [TF.png]          the transfer-function editor (1D and 2D), PNG + JSON sidecar";
    }

    @Override
    public int run(Args args) {
        List<String> positional = args.positional();
        args.rejectUnused();
        if (positional.size() > 1) throw new UsageException("one transfer function at a time, got " + positional);
        ViewCommand.requireDisplay();
        TransferFunctionEditorFrame.main(positional.toArray(new String[0]));
        return KEEP_RUNNING;
    }
}
