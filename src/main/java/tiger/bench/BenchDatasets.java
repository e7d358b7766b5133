package tiger.bench;

import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import tiger.volume.SyntheticVolumes;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;

/**
 * The benchmark's volumes: four real scans of different size and sparsity from the shared datasets folder
 * ({@code -Dtiger.shared}, default {@code ../shared}; see its {@code datasets/README.md}), and the Marschner–Lobb
 * signal, whose smooth, known field makes discretization error visible. Each is read on first use and kept for
 * the run. A dataset that is missing or unreadable is skipped with a message, not an error, so that the
 * benchmark runs wherever some of them are.
 */
public final class BenchDatasets {
    /** The real datasets, smallest first. */
    public static final List<String> REAL = List.of("engine", "cthead", "vhf_head_ct", "bunny_ct");

    /** Where a real dataset lives under {@code datasets/} and how it is read. */
    record Source(String path, ReadOptions options, String origin) {}

    private static final Map<String, Source> SOURCES = Map.of(
            "engine",
                    new Source(
                            "engine/engine_256x256x128_uint8.raw",
                            ReadOptions.builder()
                                    .raw(256, 256, 128, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                                    .build(),
                            "volvis.org engine block CT (General Electric), via the Open SciVis Datasets"),
            "cthead",
                    new Source(
                            "cthead/slices/CThead.%d",
                            ReadOptions.builder()
                                    .raw(256, 256, 0, VoxelType.UINT16, ByteOrder.BIG_ENDIAN, 1, 1, 2)
                                    .slices(1, 113)
                                    .build(),
                            "Stanford CThead (Marc Levoy / UNC), as in the original thesis"),
            "vhf_head_ct",
                    new Source(
                            "vhf_head_ct/dicom",
                            ReadOptions.defaults(),
                            "Visible Human Female head CT (NLM), every second slice"),
            "bunny_ct",
                    new Source(
                            "bunny_ct/slices/%03d.raw.gz",
                            ReadOptions.builder()
                                    .raw(512, 512, 0, VoxelType.INT16, ByteOrder.BIG_ENDIAN, 0.337891, 0.337891, 0.5)
                                    .slices(1, 361)
                                    .build(),
                            "Stanford bunny CT (Terry Yoo / Stanford Radiology)"));

    private final Path root;
    private final Map<String, Optional<Dataset>> loaded = new LinkedHashMap<>();
    private final List<String> skipped = new ArrayList<>();
    private Dataset marschnerLobb;

    /** The datasets under {@code shared/datasets}. */
    public BenchDatasets(Path shared) {
        this.root = shared.resolve("datasets");
    }

    /** The datasets of the shared folder this JVM was pointed at ({@code -Dtiger.shared}, default {@code ../shared}). */
    public static BenchDatasets shared() {
        return new BenchDatasets(Path.of(System.getProperty("tiger.shared", "../shared")));
    }

    /** The real dataset {@code name} (one of {@link #REAL}), or empty when it is missing or unreadable. */
    public synchronized Optional<Dataset> real(String name) {
        Source source = source(name);
        return loaded.computeIfAbsent(name, n -> read(n, source));
    }

    /** Those of {@code names} that could be read, in that order. */
    public List<Dataset> real(List<String> names) {
        return names.stream().map(this::real).flatMap(Optional::stream).toList();
    }

    /** The Marschner–Lobb signal on its usual 41³ grid. */
    public synchronized Dataset marschnerLobb() {
        if (marschnerLobb == null) {
            marschnerLobb = new Dataset(
                    "marschner_lobb",
                    SyntheticVolumes.marschnerLobb(),
                    null,
                    "Marschner–Lobb test signal (f_M = 6, α = 0.25), generated");
        }
        return marschnerLobb;
    }

    /** How the real dataset {@code name} is read, and the path it is read from (a file, folder or slice pattern). */
    Source source(String name) {
        Source source = SOURCES.get(name);
        if (source == null) throw new IllegalArgumentException("unknown dataset '" + name + "'; known: " + REAL);
        return source;
    }

    Path path(String name) {
        return root.resolve(source(name).path());
    }

    /** Why datasets were skipped, one message each. */
    public synchronized List<String> skipped() {
        return List.copyOf(skipped);
    }

    private Optional<Dataset> read(String name, Source source) {
        Path path = root.resolve(source.path());
        Path existing = source.path().contains("%") ? path.getParent() : path;
        if (!Files.exists(existing)) {
            skip(name + ": skipped, " + existing.toAbsolutePath().normalize() + " does not exist"
                    + " (point -Dtiger.shared at the folder that holds datasets/)");
            return Optional.empty();
        }
        try {
            return Optional.of(new Dataset(name, Volumes.read(path, source.options()), path, source.origin()));
        } catch (VolumeException e) {
            skip(name + ": skipped, " + e.getMessage());
            return Optional.empty();
        }
    }

    private void skip(String message) {
        skipped.add(message);
        System.out.println("bench: dataset " + message);
    }
}
