package tiger.volume.io;

import java.util.Set;

/** The DICOM attributes a volume is read from, by tag (group in the high 16 bits). */
final class DicomTags {
    private DicomTags() {}

    static final int TRANSFER_SYNTAX = 0x00020010,
            SOP_CLASS = 0x00080016,
            SERIES_UID = 0x0020000E,
            INSTANCE_NUMBER = 0x00200013,
            POSITION = 0x00200032,
            ORIENTATION = 0x00200037,
            SAMPLES_PER_PIXEL = 0x00280002,
            PHOTOMETRIC = 0x00280004,
            FRAMES = 0x00280008,
            ROWS = 0x00280010,
            COLUMNS = 0x00280011,
            PIXEL_SPACING = 0x00280030,
            BITS_ALLOCATED = 0x00280100,
            BITS_STORED = 0x00280101,
            HIGH_BIT = 0x00280102,
            PIXEL_REPRESENTATION = 0x00280103,
            WINDOW_CENTER = 0x00281050,
            WINDOW_WIDTH = 0x00281051,
            RESCALE_INTERCEPT = 0x00281052,
            RESCALE_SLOPE = 0x00281053,
            SLICE_THICKNESS = 0x00180050,
            SPACING_BETWEEN_SLICES = 0x00180088,
            LUT_DESCRIPTOR = 0x00283002,
            LUT_DATA = 0x00283006,
            GRID_FRAME_OFFSETS = 0x3004000C,
            DOSE_GRID_SCALING = 0x3004000E,
            PIXEL_DATA = 0x7FE00010;
    /** Sequences read item by item. */
    static final int MODALITY_LUT = 0x00283000,
            VOI_LUT = 0x00283010,
            SHARED_GROUPS = 0x52009229,
            PER_FRAME_GROUPS = 0x52009230,
            PLANE_POSITION = 0x00209113,
            PLANE_ORIENTATION = 0x00209116,
            PIXEL_MEASURES = 0x00289110,
            VALUE_TRANSFORMATION = 0x00289145,
            FRAME_VOI_LUT = 0x00289132;

    static final Set<Integer> KEPT = Set.of(
            TRANSFER_SYNTAX,
            SOP_CLASS,
            SERIES_UID,
            INSTANCE_NUMBER,
            POSITION,
            ORIENTATION,
            SAMPLES_PER_PIXEL,
            PHOTOMETRIC,
            FRAMES,
            ROWS,
            COLUMNS,
            PIXEL_SPACING,
            BITS_ALLOCATED,
            BITS_STORED,
            HIGH_BIT,
            PIXEL_REPRESENTATION,
            WINDOW_CENTER,
            WINDOW_WIDTH,
            RESCALE_INTERCEPT,
            RESCALE_SLOPE,
            SLICE_THICKNESS,
            SPACING_BETWEEN_SLICES,
            LUT_DESCRIPTOR,
            LUT_DATA,
            GRID_FRAME_OFFSETS,
            DOSE_GRID_SCALING);
    static final Set<Integer> SEQUENCES = Set.of(
            MODALITY_LUT,
            VOI_LUT,
            SHARED_GROUPS,
            PER_FRAME_GROUPS,
            PLANE_POSITION,
            PLANE_ORIENTATION,
            PIXEL_MEASURES,
            VALUE_TRANSFORMATION,
            FRAME_VOI_LUT);
}
