package tiger.volume.io;

import static tiger.volume.io.DicomTags.*;

import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * What one DICOM file says about its image, single- or multi-frame: the attributes a volume needs, from the top
 * level or, in an enhanced image, from its shared and per-frame functional groups; and where its pixels are.
 * @param positions     Image Position (Patient) of each frame (Plane Position Sequence, or the image's position
 *                      moved along the normal by the Grid Frame Offset Vector); null when the file has none
 * @param orientation   Image Orientation (Patient): row then column direction cosines, or null when absent
 * @param pixelSpacing  Pixel Spacing: between rows (y), then between columns (x); 1, 1 when absent
 * @param sliceSpacing  Spacing Between Slices, else Slice Thickness, else 1: for a series without positions
 * @param bitsStored    the bits of each sample that hold the value: higher bits are cleared, or the sign extended
 * @param lut           the Modality LUT, applied to the stored values instead of the rescale; null when absent
 * @param window        the display window the file suggests, {@code [lo, hi]} in physical values; null when none
 * @param warnings      what was read past, for the user
 */
record DicomImage(
        Path file,
        DicomSyntax syntax,
        DicomPixelData pixels,
        String seriesUid,
        int instanceNumber,
        int frames,
        double[][] positions,
        double[] orientation,
        int rows,
        int columns,
        int bitsAllocated,
        int bitsStored,
        boolean signed,
        double[] pixelSpacing,
        double sliceSpacing,
        double slope,
        double intercept,
        ModalityLut lut,
        double[] window,
        List<String> warnings) {
    /** Bytes of one frame's samples as stored natively: 1-bit frames are packed and need not start on a byte. */
    long frameBytes() {
        return bitsAllocated == 1 ? ((long) rows * columns + 7) / 8 : (long) rows * columns * (bitsAllocated / 8);
    }

    /** Bytes of one frame as a volume holds it: one byte per 1-bit sample. */
    long sliceBytes() {
        return (long) rows * columns * voxelType().bytes();
    }

    ByteOrder order() {
        return syntax.order;
    }

    VoxelType voxelType() {
        switch (bitsAllocated) {
            case 1:
                return VoxelType.UINT8;
            case 8:
                return signed ? VoxelType.INT8 : VoxelType.UINT8;
            case 16:
                return signed ? VoxelType.INT16 : VoxelType.UINT16;
            default:
                return signed ? VoxelType.INT32 : VoxelType.UINT32;
        }
    }

    /** Whether frames can be copied from the file as they are: native data whose frames start on a byte. */
    boolean copiesFrames() {
        return !syntax.encapsulated() && bitsAllocated != 1;
    }

    /** The image that {@code f} holds, checked so that its pixels can be read. */
    static DicomImage of(DicomFile f) throws VolumeException {
        Path file = f.file();
        DicomElements e = f.elements();
        int rows = e.unsigned(ROWS, -1), columns = e.unsigned(COLUMNS, -1), bits = e.unsigned(BITS_ALLOCATED, -1);
        if (rows <= 0 || columns <= 0) throw new VolumeException(file, "has no valid Rows and Columns");
        if (bits != 1 && bits != 8 && bits != 16 && bits != 32) {
            throw new VolumeException(file, "has " + bits + " bits allocated per pixel; 1, 8, 16 and 32 are read");
        }
        int samples = e.unsigned(SAMPLES_PER_PIXEL, 1);
        String photometric = e.text(PHOTOMETRIC);
        if (photometric.equals("PALETTE COLOR")) {
            throw new VolumeException(
                    file,
                    "is a PALETTE COLOR image: its pixels are indices into a colour table, not"
                            + " values; only greyscale (MONOCHROME1, MONOCHROME2) images are read as volumes");
        }
        if (samples != 1) {
            throw new VolumeException(
                    file,
                    "has " + samples + " samples per pixel (" + photometric + " colour); only"
                            + " greyscale images are read as volumes");
        }
        List<String> warnings = new ArrayList<>();
        if (photometric.equals("MONOCHROME1")) {
            warnings.add(file.getFileName() + ": MONOCHROME1, which viewers show inverted (high values dark);"
                    + " the values are read as stored");
        }
        int stored = e.unsigned(BITS_STORED, bits);
        if (stored < 1 || stored > bits) {
            throw new VolumeException(file, "has " + stored + " bits stored of " + bits + " allocated");
        }
        double frameCount = e.number(FRAMES, 1);
        if (!(frameCount >= 1) || frameCount != Math.rint(frameCount) || frameCount > VoxelGrid.MAX_BYTES) {
            throw new VolumeException(file, "Number of Frames is " + frameCount);
        }
        int frames = (int) frameCount;
        checkFrameCount(file, f.pixels(), frames, (long) rows * columns * bits);
        boolean signed = e.unsigned(PIXEL_REPRESENTATION, 0) == 1;
        DicomElements shared = e.item(SHARED_GROUPS);
        List<DicomElements> perFrame = e.items(PER_FRAME_GROUPS);
        DicomElements measures = group(e, shared, perFrame, PIXEL_MEASURES, PIXEL_SPACING);
        double[] pixelSpacing = measures.numbers(PIXEL_SPACING, 2);
        double sliceSpacing = measures.number(SPACING_BETWEEN_SLICES, measures.number(SLICE_THICKNESS, 1));
        DicomElements transform = group(e, shared, perFrame, VALUE_TRANSFORMATION, RESCALE_SLOPE);
        double slope = transform.number(RESCALE_SLOPE, 1), intercept = transform.number(RESCALE_INTERCEPT, 0);
        if (e.has(DOSE_GRID_SCALING)) slope = e.number(DOSE_GRID_SCALING, 1);
        if (slope == 0 || !Double.isFinite(slope) || !Double.isFinite(intercept)) {
            throw new VolumeException(file, "has an invalid rescale: slope " + slope + ", intercept " + intercept);
        }
        double[] orientation =
                group(e, shared, perFrame, PLANE_ORIENTATION, ORIENTATION).numbers(ORIENTATION, 6);
        double[][] positions = positions(e, perFrame, frames, orientation);
        DicomImage image = new DicomImage(
                file,
                f.syntax(),
                f.pixels(),
                e.text(SERIES_UID),
                (int) e.number(INSTANCE_NUMBER, 0),
                frames,
                positions,
                orientation,
                rows,
                columns,
                bits,
                stored,
                signed,
                pixelSpacing != null ? pixelSpacing : new double[] {1, 1},
                Math.abs(sliceSpacing),
                slope,
                intercept,
                ModalityLut.of(file, e.item(MODALITY_LUT), signed),
                window(e, shared, perFrame, signed),
                List.copyOf(warnings));
        image.checkPixelData();
        return image;
    }

    /**
     * Where an enhanced image keeps an attribute: inside functional group {@code sequence} of the shared groups,
     * else of the first frame's; a classic image keeps it at the top level. The data set that holds {@code tag}.
     */
    private static DicomElements group(
            DicomElements top, DicomElements shared, List<DicomElements> perFrame, int sequence, int tag) {
        if (top.has(tag)) return top;
        for (DicomElements groups : new DicomElements[] {shared, perFrame.isEmpty() ? null : perFrame.get(0)}) {
            DicomElements item = groups == null ? null : groups.item(sequence);
            if (item != null && item.has(tag)) return item;
        }
        return top;
    }

    /** Each frame's position, from the per-frame Plane Position Sequence or the Grid Frame Offset Vector. */
    private static double[][] positions(DicomElements e, List<DicomElements> perFrame, int frames, double[] orientation)
            throws VolumeException {
        double[][] positions = new double[frames][];
        if (perFrame.size() == frames) {
            for (int n = 0; n < frames; n++) {
                DicomElements plane = perFrame.get(n).item(PLANE_POSITION);
                positions[n] = plane == null ? null : plane.numbers(POSITION, 3);
                if (positions[n] == null) return null;
            }
            return positions;
        }
        double[] position = e.numbers(POSITION, 3);
        if (position == null) return null;
        if (frames == 1) return new double[][] {position};
        double[] offsets = e.numbers(GRID_FRAME_OFFSETS);
        if (offsets == null || offsets.length != frames) return null;
        double[] normal = DicomSeriesReader.normal(orientation);
        for (int n = 0; n < frames; n++) {
            positions[n] = new double[3];
            for (int d = 0; d < 3; d++) positions[n][d] = position[d] + offsets[n] * normal[d];
        }
        return positions;
    }

    /** Window Center and Width (the first pair), or the input range of a VOI LUT; null when the file has neither. */
    private static double[] window(DicomElements e, DicomElements shared, List<DicomElements> perFrame, boolean signed)
            throws VolumeException {
        DicomElements voi = group(e, shared, perFrame, FRAME_VOI_LUT, WINDOW_CENTER);
        double[] centers = voi.numbers(WINDOW_CENTER), widths = voi.numbers(WINDOW_WIDTH);
        if (centers != null
                && widths != null
                && centers.length > 0
                && widths.length > 0
                && widths[0] >= 1
                && Double.isFinite(centers[0])
                && Double.isFinite(widths[0])) {
            // the standard's linear function: c - 0.5 ± (w - 1)/2
            double c = centers[0], w = widths[0];
            return new double[] {c - 0.5 - (w - 1) / 2, c - 0.5 + (w - 1) / 2};
        }
        DicomElements lut = e.item(VOI_LUT);
        int[] descriptor = lut == null ? null : lut.words(LUT_DESCRIPTOR);
        if (descriptor == null || descriptor.length != 3) return null;
        int entries = descriptor[0] == 0 ? 65536 : descriptor[0];
        double first = signed ? (short) descriptor[1] : descriptor[1]; // its first input, SS for signed data
        return new double[] {first, first + entries - 1};
    }

    /**
     * Checks Number of Frames against the pixel data's size before anything is allocated per frame: native frames
     * of {@code frameBits} each must fit, and an encapsulated frame takes at least one byte.
     */
    private static void checkFrameCount(Path file, DicomPixelData pixels, int frames, long frameBits)
            throws VolumeException {
        long available = pixels.isEncapsulated()
                ? pixels.fragments().stream()
                        .mapToLong(DicomPixelData.Fragment::length)
                        .sum()
                : pixels.length();
        if (pixels.isEncapsulated() ? frames > available : (double) frames * frameBits > 8.0 * available) {
            throw new VolumeException(
                    file,
                    "Number of Frames is " + frames + ", more than its " + available + " bytes of pixel data can hold");
        }
    }

    /** Checks that the pixel data hold every frame the header promises, before anything is allocated from it. */
    private void checkPixelData() throws VolumeException {
        if (pixels.isEncapsulated() != syntax.encapsulated()) {
            // the readers choose their path by the syntax, so a mismatch would read fragments as voxels or voxels as
            // fragments
            throw new VolumeException(
                    file,
                    "Pixel Data are "
                            + (pixels.isEncapsulated()
                                    ? "encapsulated (undefined length)"
                                    : "native (a defined length)")
                            + ", which its transfer syntax, " + syntax.label + ", does not allow");
        }
        if (pixels.isEncapsulated()) {
            if (pixels.fragments().size() < frames && !syntax.jpeg()) {
                throw new VolumeException(
                        file,
                        "holds " + pixels.fragments().size() + " fragments for " + frames + " frames; " + syntax.label
                                + " needs one per frame");
            }
            return;
        }
        long need = bitsAllocated == 1 ? ((long) rows * columns * frames + 7) / 8 : frameBytes() * frames;
        if (pixels.length() < need) {
            throw new VolumeException(
                    file,
                    "pixel data hold " + pixels.length() + " bytes where " + frames + " frame(s) of " + columns + "x"
                            + rows + " pixels of " + bitsAllocated + " bits need " + need);
        }
    }
}
