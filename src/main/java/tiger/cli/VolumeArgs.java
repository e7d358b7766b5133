package tiger.cli;

import java.net.URI;
import java.net.URISyntaxException;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.io.Volumes;
import tiger.volume.zarr.HttpStore;
import tiger.volume.zarr.LocalStore;
import tiger.volume.zarr.ZarrStore;

/**
 * How every subcommand takes a volume: {@code --volume PATH} for a self-describing file or a DICOM folder (or an
 * http(s) URL, an OME-Zarr store);
 * {@code --raw NX NY NZ TYPE ENDIAN [SX SY SZ]} for headerless data; {@code --slices FIRST LAST} for a slice
 * series whose PATH holds a printf-style index (with {@code --raw NX NY 0 ...}, the count comes from the range).
 */
final class VolumeArgs {
    static final String HELP = "Volume options (every command that takes a volume):\n"
            + "  --volume PATH                       a self-describing file (.nrrd .nhdr .mhd .mha .nii .nii.gz .dat .vti .vtk)\n"
            + "                                      or a DICOM or OME-Zarr folder; for a slice series a printf pattern (CThead.%d, %03d.raw);\n"
            + "                                      or the http(s) URL of an OME-Zarr store\n"
            + "  --raw NX NY NZ TYPE ENDIAN [SX SY SZ] headerless data: TYPE uint8|int8|uint16|int16|int32|uint32|\n"
            + "                                      float32|float64, ENDIAN le|be\n"
            + "  --slices FIRST LAST                 the index range of a slice series\n"
            + "  --replace-nan VALUE                 read NaN and infinite voxels as VALUE (else they fail the read)\n"
            + "  --series UID                        the DICOM series to read from a folder of several (default: the largest)\n"
            + "  --frame T                           the time point of a 4D file (NIfTI, MINC, MGH, AFNI, PAR/REC, DICOM), from 0\n"
            + "  --level N                           the resolution level of an OME-Zarr folder or URL, 0 the finest (default)";

    /** The volume as given: a path or pattern, or the http(s) URL of an OME-Zarr store. */
    private final String volume;

    private final ReadOptions options;

    private VolumeArgs(String volume, ReadOptions options) {
        this.volume = volume;
        this.options = options;
    }

    static VolumeArgs parse(Args args) {
        return parse(args, args.required("volume"));
    }

    /** The options for a volume whose path or URL came another way (a positional argument). */
    static VolumeArgs parse(Args args, String volume) {
        ReadOptions.Builder b = ReadOptions.builder();
        List<String> raw = args.values("raw", 5, 8);
        if (raw != null) {
            if (raw.size() != 5 && raw.size() != 8)
                throw new UsageException("--raw takes NX NY NZ TYPE ENDIAN [SX SY SZ]");
            int nx = Args.parseInt("raw", raw.get(0)),
                    ny = Args.parseInt("raw", raw.get(1)),
                    nz = Args.parseInt("raw", raw.get(2));
            VoxelType type;
            try {
                type = VoxelType.parse(raw.get(3));
            } catch (IllegalArgumentException e) {
                throw new UsageException("--raw: " + e.getMessage());
            }
            ByteOrder order = endian(raw.get(4));
            double sx = 1, sy = 1, sz = 1;
            if (raw.size() == 8) {
                sx = Args.parseDouble("raw", raw.get(5));
                sy = Args.parseDouble("raw", raw.get(6));
                sz = Args.parseDouble("raw", raw.get(7));
            }
            b.raw(nx, ny, nz, type, order, sx, sy, sz);
        }
        List<String> slices = args.values("slices", 2, 2);
        if (slices != null) b.slices(Args.parseInt("slices", slices.get(0)), Args.parseInt("slices", slices.get(1)));
        if (args.has("replace-nan")) b.replaceNonFinite(args.number("replace-nan", 0));
        if (args.has("series")) b.series(args.required("series"));
        int frame = args.integer("frame", 0);
        if (frame < 0) throw new UsageException("--frame must be 0 or more, got " + frame);
        b.frame(frame);
        int level = args.integer("level", 0);
        if (level < 0) throw new UsageException("--level must be 0 or more, got " + level);
        b.level(level);
        return new VolumeArgs(volume, b.build());
    }

    private static ByteOrder endian(String s) {
        switch (s.toLowerCase(Locale.ROOT)) {
            case "le":
                return ByteOrder.LITTLE_ENDIAN;
            case "be":
                return ByteOrder.BIG_ENDIAN;
            default:
                throw new UsageException("--raw: ENDIAN must be le or be, got '" + s + "'");
        }
    }

    /** {@return the volume as given} */
    String name() {
        return volume;
    }

    /** {@return the local file, folder or pattern; empty for a URL} */
    Optional<Path> path() {
        return isUrl() ? Optional.empty() : Optional.of(Path.of(volume));
    }

    Volume read() throws VolumeException {
        if (!isUrl()) return Volumes.read(Path.of(volume), options);
        try {
            return Volumes.read(new URI(volume), options);
        } catch (URISyntaxException e) {
            throw new UsageException("--volume: '" + volume + "' is no URL: " + e.getMessage());
        }
    }

    /**
     * {@return the OME-Zarr store the volume names, a folder or an http(s) URL, opened to be read brick by brick at
     * every level} The options that pick what to read of a file, or one level, are refused.
     */
    ZarrStore store() throws VolumeException {
        if (readsWhole()) {
            throw new UsageException("--stream reads an OME-Zarr store at every level; --raw, --slices, --series,"
                    + " --replace-nan, --frame and --level are for a volume read whole");
        }
        if (!isUrl()) return new LocalStore(Path.of(volume));
        try {
            return new HttpStore(new URI(volume), HttpStore.Limits.defaults());
        } catch (URISyntaxException e) {
            throw new UsageException("--volume: '" + volume + "' is no URL: " + e.getMessage());
        }
    }

    /**
     * {@return whether an option picks what to read of a file, or one level of a store: a raw layout, slices, a
     * series, NaN replacement, a time point or {@code --level}, which are for a volume read whole}
     */
    private boolean readsWhole() {
        return options.raw().isPresent()
                || options.slices().isPresent()
                || options.series().isPresent()
                || options.nonFiniteReplacement().isPresent()
                || options.frame() > 0
                || options.level() > 0;
    }

    /** {@return whether the volume is an OME-Zarr store (a URL or a Zarr folder) that no option reads whole} */
    boolean streams() {
        return (isUrl() || LocalStore.holdsZarr(Path.of(volume))) && !readsWhole();
    }

    private boolean isUrl() {
        String v = volume.toLowerCase(Locale.ROOT);
        return v.startsWith("http://") || v.startsWith("https://");
    }
}
