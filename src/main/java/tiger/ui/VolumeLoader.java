package tiger.ui;

import java.awt.BorderLayout;
import java.awt.Window;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.SwingWorker;
import tiger.volume.ProgressListener;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * Runs a long task (a volume load, a gradient computation) off the EDT behind a small dialog with a progress bar
 * and a Cancel button. The task reports stages and fractions and polls for cancellation; a cancelled task leaves nothing behind
 * and hands null to the callback, and a failure is shown in a message that names the file and the problem.
 */
final class VolumeLoader {
    /** Work that reports progress and honours cancellation. */
    interface Task<T> {
        T run(ProgressListener listener, BooleanSupplier cancelled) throws Exception;
    }

    private VolumeLoader() {}

    /** Reads a self-describing volume file or a DICOM folder. */
    static Volume read(Path path, ProgressListener listener, BooleanSupplier cancelled) throws VolumeException {
        return Volumes.read(
                path,
                ReadOptions.builder().progress(listener).cancelled(cancelled).build());
    }

    /** Starts {@code task}; {@code done} runs on the EDT with its result, or null if it was cancelled or failed. */
    static <T> void run(Window owner, String title, Task<T> task, Consumer<T> done) {
        JDialog dialog = new JDialog(owner, title);
        JProgressBar bar = new JProgressBar(0, 1000);
        bar.setStringPainted(true);
        JLabel stage = new JLabel(title);
        JButton cancel = new JButton("Cancel");
        AtomicBoolean cancelled = new AtomicBoolean();
        JPanel p = new JPanel(new BorderLayout(6, 6));
        p.setBorder(javax.swing.BorderFactory.createEmptyBorder(10, 10, 10, 10));
        p.add(stage, BorderLayout.NORTH);
        p.add(bar, BorderLayout.CENTER);
        p.add(cancel, BorderLayout.EAST);
        dialog.add(p);
        dialog.pack();
        dialog.setLocationRelativeTo(owner);
        cancel.addActionListener(e -> cancelled.set(true));

        record Step(String stage, double fraction) {}
        SwingWorker<T, Step> worker = new SwingWorker<>() {
            @Override
            protected T doInBackground() throws Exception {
                return task.run((s, f) -> publish(new Step(s, f)), cancelled::get);
            }

            @Override
            protected void process(List<Step> steps) {
                Step last = steps.get(steps.size() - 1);
                stage.setText(last.stage());
                bar.setValue((int) Math.round(1000 * last.fraction()));
            }

            @Override
            protected void done() {
                dialog.dispose();
                try {
                    done.accept(get());
                } catch (ExecutionException e) {
                    Throwable cause = e.getCause();
                    if (!(cause instanceof CancellationException)) {
                        JOptionPane.showMessageDialog(
                                owner, cause.getMessage(), title + " failed", JOptionPane.ERROR_MESSAGE);
                    }
                    done.accept(null);
                } catch (InterruptedException | CancellationException e) {
                    done.accept(null);
                }
            }
        };
        dialog.setVisible(true);
        worker.execute();
    }
}
