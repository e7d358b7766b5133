package tiger.ui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.datatransfer.DataFlavor;
import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JTabbedPane;
import javax.swing.SwingUtilities;
import javax.swing.TransferHandler;
import tiger.render.BrickedVolume;
import tiger.render.Classification;
import tiger.render.CompositingMode;
import tiger.render.GradientSource;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.GradientVolume;
import tiger.volume.JointHistogram;
import tiger.volume.TaskProgress;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.zarr.LocalStore;

/**
 * The interactive viewer: the 3D view and a slice view of the volume, its render controls, and the transfer-function
 * editor docked beside them; every edit is shown at once. Volumes open by file chooser or drag and drop, loading
 * in the background with progress and cancel ({@link VolumeLoader}); an OME-Zarr folder streams out of core. The
 * status line shows each frame's stage and time in milliseconds, and for a streamed store its streaming state ({@link
 * StreamState}); the histograms and slices of a streamed store are those of its coarsest level, as the title says. A
 * volume with an affine has its views labelled with the patient's directions and the 3D view carries an orientation
 * cube ({@link OrientationOverlay}). EDT only.
 *
 * @serial exclude
 */
public final class ViewerFrame extends JFrame {
    private static final long serialVersionUID = 1L;

    private final VolumeView view;
    private final SliceViewerPanel slices;
    private final TransferFunctionEditor editor;
    private final JLabel status = new JLabel(" ");
    private final JComboBox<CompositingMode> mode = new JComboBox<>(CompositingMode.values());
    private final FloatSlider step = new FloatSlider(0.125, 2, RenderSettings.DEFAULT_STEP);
    private final FloatSlider ert = new FloatSlider(0.5, 1, RenderSettings.DEFAULT_ERT_THRESHOLD);
    private final JCheckBox jitter = new JCheckBox("Jitter");
    private final JCheckBox skipping = new JCheckBox("Skip empty space", true);
    private final JCheckBox shaded = new JCheckBox("Shading", true);
    private final JCheckBox progressive = new JCheckBox("Progressive", true);
    private final JComboBox<GradientSource> gradient = new JComboBox<>(GradientSource.values());
    private final ClassificationChooser classification = new ClassificationChooser(this::applySettings);
    private final CropClipPanel cuts = new CropClipPanel();
    private final IsoSurfacePanel isos = new IsoSurfacePanel();
    private final OrientationOverlay orientation = new OrientationOverlay();
    private transient GradientVolume gradients;
    private boolean gradientsPending;
    private String name;
    /**
     * The file's suggested window or a streamed store's range: the value range the view normalizes by; null for the
     * volume's own range.
     */
    private transient ValueRange window;

    /**
     * A viewer of {@code volume} with {@code initial} in the editor, not yet shown; on the EDT.
     * @param volume the volume shown
     * @param name the volume's name, for the title and the status line
     * @param initial the TF the editor starts with
     */
    public ViewerFrame(Volume volume, String name, TransferFunction initial) {
        this(volume, null, name, initial);
    }

    /**
     * A viewer that streams {@code store} out of core, with {@code coarsest} (its coarsest level) in the panels that
     * need voxels in memory and {@code initial} in the editor, not yet shown; on the EDT.
     * @param store the store shown
     * @param coarsest its coarsest level, read whole ({@link OutOfCoreStore#readCoarsestLevel})
     * @param name the store's name, for the title and the status line
     * @param initial the TF the editor starts with
     */
    public ViewerFrame(OutOfCoreStore store, Volume coarsest, String name, TransferFunction initial) {
        this(coarsest, store, name, initial);
    }

    private ViewerFrame(Volume volume, OutOfCoreStore store, String name, TransferFunction initial) {
        super("Tiger DVR");
        editor = new TransferFunctionEditor(initial);
        view = new VolumeView(
                volume,
                RenderSettings.builder(1, 1)
                        .transferFunction1D(
                                TransferFunctionPresets.middleBand().bake(TransferFunction.DEFAULT_RESOLUTION))
                        .build());
        slices = new SliceViewerPanel(volume);
        view.addFrameListener(f -> status.setText(
                String.format(Locale.ROOT, "%s   last frame %.1f ms (%s)", this.name, f.milliseconds(), f.describe())
                        + (f.streaming() != null ? "   " + f.streaming().describe() : "")));
        editor.getModel().addChangeListener(e -> applySettings());
        JTabbedPane views = new JTabbedPane();
        views.addTab("3D", OrientationOverlay.over(view, orientation));
        views.addTab("Slices", slices);
        JPanel side = new JPanel(new BorderLayout());
        side.setPreferredSize(new java.awt.Dimension(480, 640));
        side.add(controls(), BorderLayout.NORTH);
        side.add(editor, BorderLayout.CENTER);
        add(views, BorderLayout.CENTER); // the view takes what the window grows by
        add(side, BorderLayout.EAST);
        status.setName("status");
        status.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        add(statusLine(status), BorderLayout.SOUTH);
        setJMenuBar(menus());
        setTransferHandler(new VolumeDrop());
        setDefaultCloseOperation(JFrame.DISPOSE_ON_CLOSE);
        if (store != null) showStore(store, volume, name);
        else showVolume(volume, name);
        pack();
    }

    /**
     * Opens a viewer on {@code volume} with {@code tf} in the editor; callable from any thread. Closing it exits the
     * JVM.
     * @param volume the volume shown
     * @param name the volume's name, for the title and the status line
     * @param tf the TF the editor starts with
     */
    public static void open(Volume volume, String name, TransferFunction tf) {
        SwingUtilities.invokeLater(() -> {
            LookAndFeels.install();
            ViewerFrame f = new ViewerFrame(volume, name, tf);
            f.setDefaultCloseOperation(JFrame.EXIT_ON_CLOSE);
            f.setLocationByPlatform(true);
            f.setVisible(true);
        });
    }

    /**
     * Opens a viewer streaming {@code store}, with {@code coarsest} in the panels and {@code tf} in the editor;
     * callable from any thread. Closing it exits the JVM.
     * @param store the store shown
     * @param coarsest its coarsest level, read whole
     * @param name the store's name, for the title and the status line
     * @param tf the TF the editor starts with
     */
    public static void open(OutOfCoreStore store, Volume coarsest, String name, TransferFunction tf) {
        SwingUtilities.invokeLater(() -> {
            LookAndFeels.install();
            ViewerFrame f = new ViewerFrame(store, coarsest, name, tf);
            f.setDefaultCloseOperation(JFrame.EXIT_ON_CLOSE);
            f.setLocationByPlatform(true);
            f.setVisible(true);
        });
    }

    /** {@return the 3D view} */
    public VolumeView volumeView() {
        return view;
    }

    /** {@return the transfer-function editor, whose every change the view shows} */
    public TransferFunctionEditor editor() {
        return editor;
    }

    /** The 3D view's patient directions and orientation cube. */
    OrientationOverlay orientation() {
        return orientation;
    }

    IsoSurfacePanel isoSurfaces() {
        return isos;
    }

    SliceViewerPanel slices() {
        return slices;
    }

    JComboBox<CompositingMode> modeChooser() {
        return mode;
    }

    private Component controls() {
        JPanel p = new JPanel();
        p.setLayout(new BoxLayout(p, BoxLayout.Y_AXIS));
        p.setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        mode.setName("mode");
        mode.setRenderer(new LabelRenderer<>(CompositingMode.class, CompositingMode::label));
        step.setFractionDigits(3);
        step.setToolTipText("sampling step in voxels");
        ert.setFractionDigits(2);
        ert.setToolTipText("front-to-back stops at this accumulated opacity; 1 disables early termination");
        p.add(row("Scheme", mode));
        p.add(row("Step (voxels)", step));
        p.add(row("Classification", classification));
        p.add(row("Early termination", ert));
        gradient.setRenderer(new LabelRenderer<>(
                GradientSource.class,
                g -> g == GradientSource.PRECOMPUTED ? "precomputed (CPU)" : "on the fly (shader)"));
        gradient.setToolTipText("where a 2D transfer function's gradient magnitude comes from");
        p.add(row("Gradient", gradient));
        JPanel checks = new JPanel();
        checks.add(shaded);
        checks.add(jitter);
        checks.add(skipping);
        progressive.setToolTipText("cheaper frames while the camera or TF changes, the exact one once it rests");
        checks.add(progressive);
        p.add(checks);
        shaded.setName("shading");
        jitter.setName("jitter");
        skipping.setName("skipping");
        p.add(cuts);
        p.add(isos);
        isos.setVisible(false); // shown with the iso scheme
        cuts.addChangeListener(e -> applySettings());
        isos.addChangeListener(e -> applySettings());
        mode.addActionListener(e -> {
            isos.setVisible(mode.getSelectedItem() == CompositingMode.ISO);
            applySettings();
        });
        step.addChangeListener(e -> applySettings());
        ert.addChangeListener(e -> applySettings());
        jitter.addActionListener(e -> applySettings());
        skipping.addActionListener(e -> applySettings());
        shaded.addActionListener(e -> applySettings());
        progressive.addActionListener(e -> view.setProgressive(progressive.isSelected()));
        gradient.addActionListener(e -> applySettings());
        return p;
    }

    /** A control with its label on the left, as the viewer's panels lay them out. */
    static JPanel row(String label, Component c) {
        JPanel r = new JPanel(new BorderLayout(6, 0));
        r.add(new JLabel(label), BorderLayout.WEST);
        r.add(c, BorderLayout.CENTER);
        r.setAlignmentX(Component.LEFT_ALIGNMENT);
        return r;
    }

    private JMenuBar menus() {
        JMenu file = new JMenu("File");
        file.add("Open volume...").addActionListener(e -> chooseVolume());
        file.add("Save screenshot...").addActionListener(e -> screenshot());
        file.addSeparator();
        file.add(editor.getOpenAction());
        file.add(editor.getSaveAction());
        file.add(editor.getSaveAsAction());
        file.addSeparator();
        file.add("Close").addActionListener(e -> dispose());
        JMenu edit = new JMenu("Edit");
        edit.add(editor.getUndoAction());
        edit.add(editor.getRedoAction());
        JMenu viewMenu = new JMenu("View");
        viewMenu.add("Reset view").addActionListener(e -> view.resetView());
        JMenu presets = new JMenu("Presets");
        for (javax.swing.Action a : editor.getPresetActions()) presets.add(a);
        JMenuBar bar = new JMenuBar();
        bar.add(file);
        bar.add(edit);
        bar.add(viewMenu);
        bar.add(presets);
        return bar;
    }

    /**
     * The status line's holder: a validate root, so that the text each frame sets lays out this line alone, not the
     * whole window (a drag shows 15-20 frames a second).
     */
    private static JPanel statusLine(JLabel label) {
        JPanel line = new JPanel(new BorderLayout()) {
            private static final long serialVersionUID = 1L;

            @Override
            public boolean isValidateRoot() {
                return true;
            }
        };
        line.add(label, BorderLayout.CENTER);
        return line;
    }

    /** Rebuilds the render settings from the controls and the editor's TF. */
    private void applySettings() {
        CompositingMode m = (CompositingMode) mode.getSelectedItem();
        GradientSource g = (GradientSource) gradient.getSelectedItem();
        TransferFunction tf = editor.getModel().getValue();
        RenderSettings.Builder b = view.settings().toBuilder()
                .valueRange(window)
                .mode(m)
                .step(step.getValue())
                .ertThreshold(ert.getValue())
                .jitter(jitter.isSelected())
                .skipEmptySpace(skipping.isSelected())
                .gradientSource(g)
                .shading(shaded.isSelected() ? Shading.DEFAULT : null)
                .clipping(cuts.clipping(view.camera()))
                .isoSurfaces(isos.isoSurfaces())
                .classification(Classification.MIDPOINT); // the chooser decides below, from the other settings
        TransferFunctionImage table = tf.bake(TransferFunction.DEFAULT_RESOLUTION);
        if (!tf.usesGradient()) {
            b.transferFunction1D(table);
        } else if (m.isProjection()) {
            b.transferFunction1D(null); // a projected value has no gradient: the projections show grey
        } else {
            b.transferFunction2D(table);
        }
        b.classification(classification.choose(b.build()));
        if (b.build().needsGradient() && g == GradientSource.PRECOMPUTED && gradients == null) {
            computeGradients();
            b.gradientSource(GradientSource.SHADER); // until the precomputed ones arrive
        }
        view.setSettings(b.build());
    }

    private void computeGradients() {
        if (gradientsPending) return;
        gradientsPending = true;
        Volume v = view.volume();
        VolumeLoader.run(
                this,
                "Computing gradients",
                (listener, cancelled) -> GradientVolume.compute(v, range(v), new TaskProgress(listener, cancelled)),
                g -> {
                    gradientsPending = false;
                    if (g == null || view.volume() != v) return;
                    gradients = g;
                    view.setGradients(g);
                    applySettings();
                });
    }

    void showVolume(Volume v, String displayName) {
        view.setVolume(v);
        // DICOM Window Center/Width or VOI LUT: the range the file is meant for
        show(v, displayName, v.window().orElse(null), "Tiger DVR - " + displayName + " (" + v + ")");
    }

    /** Streams {@code store}, its coarsest level {@code coarsest} in the panels, normalized by the store's range. */
    void showStore(OutOfCoreStore store, Volume coarsest, String displayName) {
        view.setStore(store, coarsest);
        int[] n = store.source().dimensions(0);
        show(
                coarsest,
                displayName,
                store.valueRange(),
                String.format(
                        Locale.ROOT,
                        "Tiger DVR - %s (streamed, %dx%dx%d %s; histograms and slices of the coarsest level, %s)",
                        displayName,
                        n[0],
                        n[1],
                        n[2],
                        store.source().type().label(),
                        coarsest));
    }

    /** Points the panels at {@code v}, the view normalized by {@code normalization} (null: {@code v}'s own range). */
    private void show(Volume v, String displayName, ValueRange normalization, String title) {
        name = displayName;
        gradients = null;
        slices.setVolume(v);
        window = normalization;
        ValueRange range = range(v);
        editor.setDataRange(range);
        // both histograms scan every voxel (0.6 s for the 1D one of a 512²×361 volume, which ran on the EDT): off it
        editor.setHistogram(null);
        isos.setHistogram(null);
        VolumeLoader.run(
                this,
                "Histograms of value and gradient",
                (listener, cancelled) -> {
                    long[] values = v.histogram(256, range);
                    SwingUtilities.invokeLater(() -> {
                        if (view.volume() != v) return;
                        editor.setHistogram(values);
                        isos.setHistogram(values);
                    });
                    return JointHistogram.compute(v, range, 256, 128, new TaskProgress(listener, cancelled));
                },
                counts -> {
                    if (counts != null && view.volume() == v) editor.setHistogram2D(counts);
                });
        setTitle(title);
        view.resetView();
        applySettings();
    }

    /** {@return the range {@code v}, the volume shown, is normalized by: its window, else its own range} */
    private ValueRange range(Volume v) {
        return window != null ? window : ValueRange.of(v);
    }

    private void chooseVolume() {
        JFileChooser chooser = new JFileChooser();
        chooser.setFileSelectionMode(JFileChooser.FILES_AND_DIRECTORIES);
        chooser.setDialogTitle("Open a volume (a file, or a DICOM or OME-Zarr folder)");
        if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION)
            load(chooser.getSelectedFile().toPath());
    }

    /**
     * Loads {@code path} in the background with progress and cancel, then shows it; a Zarr folder streams, with the
     * budgets of the store shown or the defaults.
     */
    void load(Path path) {
        if (LocalStore.holdsZarr(path)) {
            OutOfCoreStore shown = view.store();
            long host = shown != null ? shown.hostBudgetBytes() : OutOfCoreStore.DEFAULT_HOST_BUDGET_BYTES;
            long gpu = shown != null ? shown.gpuBudgetBytes() : BrickedVolume.DEFAULT_GPU_BUDGET_BYTES;
            record Opened(OutOfCoreStore store, Volume coarsest) {}
            VolumeLoader.run(
                    this,
                    "Opening " + path.getFileName(),
                    (listener, cancelled) -> {
                        OutOfCoreStore store = OutOfCoreStore.open(new LocalStore(path), null, host, gpu);
                        return new Opened(store, store.readCoarsestLevel());
                    },
                    o -> {
                        if (o != null)
                            showStore(
                                    o.store(), o.coarsest(), path.getFileName().toString());
                    });
            return;
        }
        VolumeLoader.run(
                this,
                "Loading " + path.getFileName(),
                (listener, cancelled) -> VolumeLoader.read(path, listener, cancelled),
                v -> {
                    if (v != null) showVolume(v, path.getFileName().toString());
                });
    }

    private void screenshot() {
        JFileChooser chooser = new JFileChooser();
        chooser.setSelectedFile(new File("tiger-screenshot.png"));
        if (chooser.showSaveDialog(this) != JFileChooser.APPROVE_OPTION) return;
        File out = chooser.getSelectedFile();
        view.snapshot(image -> {
            try {
                if (image == null || !ImageIO.write(image, "png", out)) throw new IOException("nothing rendered yet");
                status.setText("saved " + out);
            } catch (IOException e) {
                JOptionPane.showMessageDialog(
                        this, out + ": " + e.getMessage(), "Screenshot failed", JOptionPane.ERROR_MESSAGE);
            }
        });
    }

    /** Opens the first file dropped on the window. */
    private final class VolumeDrop extends TransferHandler {
        private static final long serialVersionUID = 1L;

        @Override
        public boolean canImport(TransferSupport support) {
            return support.isDataFlavorSupported(DataFlavor.javaFileListFlavor);
        }

        @Override
        public boolean importData(TransferSupport support) {
            try {
                List<?> files = (List<?>) support.getTransferable().getTransferData(DataFlavor.javaFileListFlavor);
                if (files.isEmpty()) return false;
                load(((File) files.get(0)).toPath());
                return true;
            } catch (java.awt.datatransfer.UnsupportedFlavorException | IOException e) {
                return false;
            }
        }
    }
}
