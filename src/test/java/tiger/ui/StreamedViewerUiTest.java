package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import javax.swing.JLabel;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.render.FootprintLevels;
import tiger.render.ImageDifference;
import tiger.render.ImageEvidence;
import tiger.render.OutOfCoreStore;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.Volume;

/**
 * The viewer on a streamed store, under Xvfb: the engine written by {@code OmeZarrWriter} ({@link StreamedEngine}),
 * streamed through a host cache of 8 MiB (32 of its 97 bricks), with the viewer's own settings (shading, the middle
 * band). Its view settles on a final frame, pending 0, within the watcher's bound; at the view's height (over 250
 * pixels) the footprint rule takes level 0 everywhere, so that frame equals {@code HeadlessRenderer.stream} settled
 * with level 0 everywhere within the bricked tolerance (RMSE 0.05/255, max 1/255, as {@code OutOfCoreGLTest}: the
 * float32 rounding of atlas coordinates, whose slots differ with the order bricks arrived in). The status line shows
 * the resident bricks, the panels show the coarsest level (the title says so). The same folder, opened as a dropped
 * one is, streams as a new store within the shown one's budget, the first store's loaders stopped; closing the window
 * ends the loader threads.
 */
@Tag("ui")
class StreamedViewerUiTest {
    @Test
    void theViewerStreamsAStoreSettlesOnTheHeadlessImageAndStopsItsLoaders(@TempDir Path dir) throws Exception {
        UiTests.assumeDisplay();
        StreamedEngine.awaitNoLoaders();
        OutOfCoreStore store = StreamedEngine.open(dir, 8 << 20);
        Volume coarsest = store.readCoarsestLevel();
        ViewerFrame frame = FrameWatcher.onEdt(
                () -> new ViewerFrame(store, coarsest, "engine", TransferFunctionPresets.middleBand()));
        FrameWatcher watcher = FrameWatcher.on(frame.volumeView());
        ViewFrame settled, reopened;
        String status, title;
        long t0 = System.nanoTime();
        try {
            SwingUtilities.invokeAndWait(() -> {
                frame.setSize(700, 400);
                frame.setVisible(true);
            });
            settled = watcher.awaitFinal();
            double seconds = (System.nanoTime() - t0) / 1e9;
            status = FrameWatcher.onEdt(() -> ((JLabel) UiTests.findNamed(frame.getContentPane(), "status")).getText());
            title = FrameWatcher.onEdt(frame::getTitle);
            assertEquals(2, StreamedEngine.loaderThreads(), "the view's loaders run");
            System.out.println(
                    "the viewer settled in " + seconds + " s after " + watcher.frames.size() + " frames: " + status);
            // the store opened again as a dropped folder is: a new store, streamed by new loaders, the old ones gone
            SwingUtilities.invokeAndWait(() -> frame.load(StreamedEngine.folder(dir)));
            VolumeView view = frame.volumeView();
            reopened = watcher.await(
                    f -> f.stage() == FrameStage.FINAL && view.store() != store && f.volume() == view.volume(),
                    "the final frame of the store opened again");
            assertEquals(2, StreamedEngine.loaderThreads(), "the first store's loaders ended with it");
        } finally {
            SwingUtilities.invokeAndWait(frame::dispose);
        }
        StreamedEngine.awaitNoLoaders();
        StreamState at = settled.streaming();
        assertEquals(0, at.pendingBricks(), at.describe());
        assertEquals(coarsest, settled.volume(), "the panels' volume is the coarsest level");
        assertTrue(title.contains("coarsest level"), title);
        assertTrue(
                status.contains("bricks " + at.residentBricks() + "/" + StreamedEngine.PYRAMID_BRICKS + " resident, 0"
                        + " pending"),
                status);
        assertTrue(at.residentBricks() > 75, "level 0 and the coarsest level on the GPU: " + at.describe());
        assertEquals(
                new FootprintLevels(0, 0),
                at.levels(),
                "a view " + settled.settings().height() + " high");
        ImageDifference d = ImageEvidence.assertMatchesReference(
                "streamed viewer against the headless stream",
                settled.image(),
                StreamedEngine.headless(store, settled.settings(), Double.NEGATIVE_INFINITY),
                null);
        assertEquals(
                0, reopened.streaming().pendingBricks(), reopened.streaming().describe());
        assertEquals(8 << 20, reopened.streaming().hostBudgetBytes(), "the shown store's budget");
        System.out.println(settled.settings().width() + "x" + settled.settings().height()
                + " against the headless stream at level 0: " + d);
    }
}
