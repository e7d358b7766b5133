package tiger.volume.io;

import java.nio.ByteOrder;
import java.nio.file.Path;

/**
 * What one DICOM file says about its image: the attributes a volume needs and where its pixels are.
 * @param position      Image Position (Patient), or null when absent
 * @param orientation   Image Orientation (Patient): row then column direction cosines, or null when absent
 * @param pixelSpacing  Pixel Spacing: between rows (y), then between columns (x); 1, 1 when absent
 * @param sliceSpacing  Spacing Between Slices, else Slice Thickness, else 1: for a series without positions
 * @param pixelOffset   the file offset of the first pixel byte
 */
record DicomImage(Path file, String seriesUid, int instanceNumber, double[] position, double[] orientation,
                  int rows, int columns, int bitsAllocated, boolean signed, double[] pixelSpacing, double sliceSpacing,
                  double slope, double intercept, ByteOrder order, long pixelOffset) {
    long pixelBytes() { return (long) rows * columns * (bitsAllocated / 8); }
}
