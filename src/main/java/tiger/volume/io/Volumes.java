package tiger.volume.io;

import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.zarr.HttpStore;

/**
 * Reads volumes from the formats CT, MRI and simulation data come in, picking the reader by magic bytes, name and
 * options. Formats: headerless raw (plain or gzip) and slice series (raw slices, or 8/16-bit PNG/TIFF images) given
 * a {@link RawLayout} and {@link SliceRange}; volvis {@code .dat}; NRRD {@code .nrrd}/{@code .nhdr}; MetaImage
 * {@code .mhd}/{@code .mha}; NIfTI-1 {@code .nii}/{@code .nii.gz}; MINC 1 {@code .mnc}; FreeSurfer MGH
 * {@code .mgh}/{@code .mgz}; AFNI {@code .HEAD}/{@code .BRIK}; Philips {@code .PAR}/{@code .REC}; DICOM series (a
 * folder, or one of its files);
 * VTK XML {@code .vti}; legacy VTK {@code .vtk} structured points; SLC {@code .slc}; vtk.js image folders; OME-Zarr
 * and Zarr v2 folders (one level, {@link ReadOptions#level()}), also over http(s) ({@link #read(URI, ReadOptions)}).
 */
public final class Volumes {
    /** Bytes of a file given to the readers to recognize it: enough for NIfTI's and DICOM's magic. */
    private static final int HEAD_BYTES = 1024;

    /**
     * In the order they are asked: what the options ask for first, then the formats with magic bytes, then those
     * known by name alone; the vtk.js folder (which has an index) before any other folder, a DICOM series.
     */
    private static final List<VolumeReader> READERS = List.of(
            new SliceSeriesReader(),
            new RawReader(),
            new NrrdReader(),
            new NiftiReader(),
            new MincReader(),
            new MghReader(),
            new AfniReader(),
            new ParRecReader(),
            new VtiReader(),
            new LegacyVtkReader(),
            new SlcReader(),
            new VtkJsReader(),
            new OmeZarrReader(),
            new DicomSeriesReader(),
            new MetaImageReader(),
            new VolvisDatReader());

    private Volumes() {}

    /**
     * Reads a volume whose format has a header, with default options.
     * @param path the file or folder
     * @return the volume
     * @throws VolumeException naming the file and what is wrong with it
     */
    public static Volume read(Path path) throws VolumeException {
        return read(path, ReadOptions.defaults());
    }

    /**
     * Reads the volume at {@code path}: a file, a folder (DICOM series, vtk.js image) or a slice pattern such as
     * {@code slices/CThead.%d}.
     * @param path the file, folder or pattern
     * @param options what the data cannot say about itself, progress and cancellation
     * @return the volume
     * @throws VolumeException naming the file and what is wrong with it
     * @throws java.util.concurrent.CancellationException when the options' cancellation flag is raised
     */
    public static Volume read(Path path, ReadOptions options) throws VolumeException {
        byte[] head = head(path);
        for (VolumeReader reader : READERS) {
            if (!reader.canRead(path, head, options)) continue;
            if (options.frame() > 0 && !reader.readsTimePoints()) {
                throw new VolumeException(
                        path,
                        "holds one volume; --frame " + options.frame()
                                + " reads a time point of a 4D file (NIfTI, MINC, MGH, AFNI, PAR/REC, DICOM series)");
            }
            if (options.series().isPresent() && !reader.readsSeries()) {
                throw new VolumeException(
                        path, "is no DICOM folder; --series " + options.series().get() + " picks a series of one");
            }
            return reader.read(path, options);
        }
        if (!Files.exists(path)) throw new VolumeException(path, "no such file or folder");
        throw new VolumeException(
                path,
                "unknown volume format; a headerless file needs its layout (option --raw NX NY NZ TYPE ENDIAN [SX SY SZ])");
    }

    /**
     * Reads one level ({@link ReadOptions#level()}) of the OME-Zarr image or Zarr v2 array stored below an http(s)
     * URL, with {@link HttpStore.Limits#defaults()}.
     * @param url the store's base URL
     * @param options the level, progress and cancellation; the options of files (raw layout, slices, series,
     *                frame) are refused
     * @return the volume
     * @throws VolumeException naming the URL (or the key of it) and what is wrong
     */
    public static Volume read(URI url, ReadOptions options) throws VolumeException {
        if (options.raw().isPresent()
                || options.slices().isPresent()
                || options.series().isPresent()
                || options.frame() > 0) {
            throw new VolumeException(
                    url.toString(),
                    "is an OME-Zarr store over http(s), of which --level picks a level;"
                            + " --raw, --slices, --series and --frame are for files",
                    null);
        }
        return OmeZarrReader.read(new HttpStore(url, HttpStore.Limits.defaults()), url.toString(), options);
    }

    /**
     * The DICOM series in {@code folder}: UID, files, frames, and why one cannot be read; what {@code ./tiger info}
     * lists for a folder of several. Empty for a folder without DICOM images.
     * @param folder the folder to look in
     * @return one summary per series
     * @throws VolumeException when the folder cannot be listed or a file's header is broken
     */
    public static List<DicomSeriesSummary> dicomSeries(Path folder) throws VolumeException {
        return DicomSeriesReader.summaries(folder);
    }

    private static byte[] head(Path path) {
        if (!Files.isRegularFile(path)) return new byte[0];
        try {
            return VolumeFiles.head(path, HEAD_BYTES);
        } catch (VolumeException e) {
            // recognition goes by name then; the reader that takes the file meets the same failure and reports it
            return new byte[0];
        }
    }
}
