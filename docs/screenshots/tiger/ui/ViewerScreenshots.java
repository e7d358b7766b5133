package tiger.ui;

import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.ShortBuffer;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Rgba;
import tiger.render.CompositingMode;
import tiger.render.IsoSurface;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VoxelType;
import tiger.volume.io.Volumes;

/**
 * The README's picture of the viewer on an oriented dataset: the Visible Human head CT (a DICOM series in LPS) as two
 * shaded isosurfaces, skin and bone, with the patient directions at the view's edges, the orientation cube and the
 * iso thumbs over the histogram. A documentation program, not a test: {@code ViewerScreenshots SERIES DIR} writes
 * DIR/viewer-oriented.png.
 *
 * <p>The series is first restacked in the display frame's axis order (i towards the patient's left, j superior, k
 * anterior, docs/rendering.md section 7) with the affine updated to match, so that the picture shows the patient where
 * the labels say whether or not the renderers place the box by the affine.
 */
final class ViewerScreenshots {
    public static void main(String[] args) throws Exception {
        if (args.length != 2) throw new IllegalArgumentException("usage: ViewerScreenshots SERIES DIR");
        int status = 0;
        try {
            shoot(Path.of(args[0]), new File(args[1]));
        } catch (Exception e) {
            e.printStackTrace();
            status = 1;
        }
        System.exit(status); // the viewer's render thread and the AWT threads would keep the JVM
    }

    private static void shoot(Path series, File dir) throws Exception {
        long t0 = System.nanoTime();
        Volume head = inDisplayOrder(Volumes.read(series));
        System.err.printf("read and restacked %s in %.1f s%n", head, (System.nanoTime() - t0) / 1e9);
        ValueRange range = head.window().orElse(ValueRange.of(head));
        List<IsoSurface> surfaces = List.of(
                new IsoSurface(range.normalize(-300), new Rgba(0.95, 0.72, 0.6, 0.35)),
                new IsoSurface(range.normalize(350), new Rgba(1, 0.95, 0.85, 1)));
        ViewerFrame frame = onEdt(() -> {
            LookAndFeels.install();
            ViewerFrame f = new ViewerFrame(head, "vhf_head_ct", TransferFunctionPresets.middleBand());
            f.setSize(1180, 760);
            f.setVisible(true);
            return f;
        });
        Camera camera = Camera.defaults().withOrbit(35, 15, 2.0);
        CountDownLatch shown = new CountDownLatch(1);
        SwingUtilities.invokeAndWait(() -> {
            frame.volumeView().addFrameListener(f -> {
                if (f.stage() == FrameStage.FINAL
                        && f.settings().camera().equals(camera)
                        && f.settings().isoSurfaces().equals(surfaces)) shown.countDown();
            });
            frame.modeChooser().setSelectedItem(CompositingMode.ISO);
            frame.isoSurfaces().slider().setSurfaces(surfaces);
            frame.volumeView().setCamera(camera);
        });
        if (!shown.await(10, TimeUnit.MINUTES)) throw new IllegalStateException("no final frame in 10 minutes");
        System.err.printf("rendered after %.1f s%n", (System.nanoTime() - t0) / 1e9);
        SwingUtilities.invokeAndWait(
                () -> frame.getRootPane().paintImmediately(frame.getRootPane().getBounds()));
        BufferedImage window = new Robot().createScreenCapture(frame.getBounds());
        ImageIO.write(window, "png", new File(dir, "viewer-oriented.png"));
    }

    private static <T> T onEdt(java.util.concurrent.Callable<T> call) throws Exception {
        java.util.concurrent.FutureTask<T> task = new java.util.concurrent.FutureTask<>(call);
        SwingUtilities.invokeAndWait(task);
        return task.get();
    }

    /**
     * {@code v}, an LPS series (i towards the left, j posterior, k superior), restacked so that i runs left, j
     * superior and k anterior, with its affine's columns moved along.
     */
    private static Volume inDisplayOrder(Volume v) {
        Mat4 m = v.affine().orElseThrow(() -> new IllegalArgumentException("the series has no affine"));
        if (!tiger.volume.PatientOrientation.code(m).equals("LPS")) {
            throw new IllegalArgumentException(
                    "expected an LPS series, got " + tiger.volume.PatientOrientation.code(m));
        }
        int nx = v.nx(), ny = v.ny(), nz = v.nz();
        Volume.Builder b = Volume.builder(nx, nz, ny, VoxelType.INT16).spacing(v.sx(), v.sz(), v.sy());
        ShortBuffer out = b.allocate().asShortBuffer();
        // voxel (i', j', k') of the new volume is the old (i, ny − 1 − k', j'); i' runs fastest, then j', then k'
        for (int kNew = 0; kNew < ny; kNew++)
            for (int jNew = 0; jNew < nz; jNew++)
                for (int i = 0; i < nx; i++) out.put((short) Math.round(v.value(i, ny - 1 - kNew, jNew)));
        // so M'·(i', j', k') = M·(i', ny − 1 − k', j'): columns i, k, −j, the origin at the old voxel (0, ny − 1, 0)
        Mat4 display = Mat4.ofRows(
                m.get(0, 0),
                m.get(0, 2),
                -m.get(0, 1),
                m.get(0, 3) + (ny - 1) * m.get(0, 1),
                m.get(1, 0),
                m.get(1, 2),
                -m.get(1, 1),
                m.get(1, 3) + (ny - 1) * m.get(1, 1),
                m.get(2, 0),
                m.get(2, 2),
                -m.get(2, 1),
                m.get(2, 3) + (ny - 1) * m.get(2, 1),
                0,
                0,
                0,
                1);
        Volume restacked = b.build().withAffine(display);
        return v.window().map(restacked::withWindow).orElse(restacked);
    }
}
