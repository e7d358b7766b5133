package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import com.jogamp.opengl.GL3ES3;
import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Toolkit;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.FutureTask;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import javax.swing.JFrame;
import javax.swing.JPanel;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.Framebuffer;
import tiger.core.GLObjectCounter;
import tiger.core.GLObjectCounter.Kind;
import tiger.core.GLScene;
import tiger.core.SwingGLView;
import tiger.render.ImageDifference;
import tiger.render.RenderSettings;
import tiger.render.TestTransferFunctions;
import tiger.render.VolumeRenderer;
import tiger.render.VolumeTexture;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * A {@link SwingGLView} taken out of its window and put back, which destroys its GL context and makes a new one,
 * and shrunk to 0×0 and grown again: it must show the same picture each time, with the scene freed and rebuilt in
 * between and no error on the GL thread. Needs a display (run under Xvfb).
 */
@Tag("ui")
class SwingViewReattachUITest {
    private static final int SIZE = 96;
    private static final long TIMEOUT_MS = 30_000;

    /** A volume rendered by a {@link VolumeRenderer} made in every new context, counting what happens to it. */
    private static final class CountingScene implements GLScene {
        private final Volume volume = SyntheticVolumes.marschnerLobb(17);
        final AtomicInteger inits = new AtomicInteger(), frames = new AtomicInteger(), disposals = new AtomicInteger();
        /** Each context's live GL objects just after the scene freed its own, when more than the view's are left. */
        final List<String> leftAtDispose = new CopyOnWriteArrayList<>();

        private VolumeTexture texture;
        private VolumeRenderer renderer;

        @Override
        public void init(GL3ES3 gl) {
            texture = new VolumeTexture(volume);
            texture.upload(gl);
            renderer = new VolumeRenderer(gl, texture);
            inits.incrementAndGet();
        }

        @Override
        public Framebuffer render(GL3ES3 gl, int width, int height) {
            renderer.render(
                    gl,
                    RenderSettings.builder(width, height)
                            .transferFunction1D(TestTransferFunctions.ramp1D())
                            .build());
            frames.incrementAndGet();
            return renderer.target();
        }

        @Override
        public void dispose(GL3ES3 gl) {
            renderer.dispose(gl);
            texture.dispose(gl);
            // what the view itself keeps until after this call: its one program and its triangle's vertex array
            GLObjectCounter left = GLObjectCounter.of(gl);
            if (left.live(Kind.TEXTURE) + left.live(Kind.FRAMEBUFFER) + left.live(Kind.SHADER) != 0
                    || left.live(Kind.PROGRAM) != 1
                    || left.live(Kind.VERTEX_ARRAY) != 1) {
                leftAtDispose.add(left.toString());
            }
            disposals.incrementAndGet();
        }
    }

    @Test
    void aViewRemovedAndAddedAgainShowsTheSamePicture() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "needs a display: run the UI tests under xvfb-run -a");
        CountingScene scene = new CountingScene();
        List<Throwable> errors = new CopyOnWriteArrayList<>();
        JFrame[] frame = new JFrame[1];
        JPanel[] holder = new JPanel[1];
        SwingGLView view = onEdt(() -> new SwingGLView(scene));
        view.setErrorHandler(errors::add);
        SwingUtilities.invokeAndWait(() -> {
            holder[0] = new JPanel(null);
            holder[0].setPreferredSize(new Dimension(SIZE, SIZE));
            view.setBounds(0, 0, SIZE, SIZE);
            holder[0].add(view);
            frame[0] = new JFrame("reattach");
            frame[0].add(holder[0]);
            frame[0].pack();
            frame[0].setVisible(true);
        });
        try {
            BufferedImage first = shownAfter(view, scene, () -> {});
            assertTrue(RenderComparison.nonBlackPixels(first) > 0, "the view shows the volume");

            SwingUtilities.invokeAndWait(() -> {
                holder[0].remove(view);
                holder[0].repaint();
            });
            await(() -> scene.disposals.get() == 1, "the scene is disposed with its context");
            BufferedImage again = shownAfter(view, scene, () -> holder[0].add(view));
            assertEquals(2, scene.inits.get(), "the scene was built anew in the new context");
            assertEquals(0, ImageDifference.of(first, again).max(), "the same picture after re-adding the view");

            SwingUtilities.invokeAndWait(() -> view.setBounds(0, 0, 0, 0));
            BufferedImage regrown = shownAfter(view, scene, () -> view.setBounds(0, 0, SIZE, SIZE));
            assertEquals(0, ImageDifference.of(first, regrown).max(), "the same picture after 0×0 and back");
        } finally {
            SwingUtilities.invokeAndWait(() -> frame[0].dispose());
        }
        await(() -> scene.disposals.get() == scene.inits.get(), "every context's scene disposed");
        assertEquals(List.of(), errors, "errors on the GL thread");
        assertEquals(List.of(), scene.leftAtDispose, "the scene freed what it made");
    }

    /** Does {@code change} on the EDT, waits for a new frame and returns what the screen shows of the view. */
    private static BufferedImage shownAfter(SwingGLView view, CountingScene scene, Runnable change) throws Exception {
        int frames = scene.frames.get();
        SwingUtilities.invokeAndWait(() -> {
            change.run();
            view.revalidate();
            view.requestFrame();
        });
        await(() -> scene.frames.get() > frames, "a new frame");
        // GLJPanel renders inside its paint on the EDT and draws the image in that same paint: once the EDT is past
        // it and X is flushed, the screen shows the new frame
        SwingUtilities.invokeAndWait(Toolkit.getDefaultToolkit()::sync);
        Point at = onEdt(view::getLocationOnScreen);
        return new Robot().createScreenCapture(new Rectangle(at.x, at.y, SIZE, SIZE));
    }

    private static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (!condition.getAsBoolean()) {
            assertTrue(System.currentTimeMillis() < end, "timed out waiting for " + what);
            Thread.sleep(20);
        }
    }

    private static <T> T onEdt(Callable<T> call) throws Exception {
        FutureTask<T> task = new FutureTask<>(call);
        SwingUtilities.invokeAndWait(task);
        return task.get();
    }
}
