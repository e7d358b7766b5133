package tiger.volume.io;

import java.util.List;

/**
 * Where one DICOM file's Pixel Data lie. Native data: {@code length} bytes from {@code offset}, an offset into the
 * decoded stream when the data set is deflated (then {@code streamStart} is where the deflate stream begins in the
 * file). Encapsulated data: the fragments in file order, and the Basic Offset Table (frame starts relative to the
 * first fragment's item; empty when the file leaves it out).
 */
record DicomPixelData(long offset, long length, long streamStart, List<Fragment> fragments, long[] offsetTable) {
    /** One encapsulated fragment: its bytes and, for the offset table, where its item header starts. */
    record Fragment(long itemStart, long offset, long length) {}

    static DicomPixelData nativeData(long offset, long length, long streamStart) {
        return new DicomPixelData(offset, length, streamStart, List.of(), new long[0]);
    }

    static DicomPixelData encapsulated(List<Fragment> fragments, long[] offsetTable) {
        return new DicomPixelData(-1, -1, -1, List.copyOf(fragments), offsetTable);
    }

    boolean isEncapsulated() {
        return offset < 0;
    }

    boolean isDeflated() {
        return streamStart >= 0;
    }
}
