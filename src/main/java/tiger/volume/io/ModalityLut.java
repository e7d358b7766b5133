package tiger.volume.io;

import java.nio.ByteBuffer;
import java.nio.file.Path;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * A DICOM Modality LUT: stored value {@code s} becomes {@code table[clamp(s − first, 0, n − 1)]}, the physical
 * value, in place of Rescale Slope and Intercept. Its outputs are {@code bits}-bit unsigned integers.
 */
record ModalityLut(int first, int[] table, int bits) {
    /** The LUT of a Modality LUT Sequence item; null without one. */
    static ModalityLut of(Path file, DicomElements item, boolean signed) throws VolumeException {
        if (item == null) return null;
        int[] descriptor = item.words(DicomTags.LUT_DESCRIPTOR);
        if (descriptor == null || descriptor.length != 3) {
            throw new VolumeException(file, "has a Modality LUT without a three-value LUT Descriptor (0028,3002)");
        }
        int entries = descriptor[0] == 0 ? 65536 : descriptor[0];
        int first = signed ? (short) descriptor[1] : descriptor[1], bits = descriptor[2];
        if (bits < 1 || bits > 16) throw new VolumeException(file, "has a Modality LUT of " + bits + " bits per entry");
        byte[] data = item.bytes(DicomTags.LUT_DATA);
        if (data == null) throw new VolumeException(file, "has a Modality LUT without LUT Data (0028,3006)");
        int[] table;
        if (data.length / 2 >= entries) {
            table = java.util.Arrays.copyOf(item.words(DicomTags.LUT_DATA), entries);
        } else if (bits <= 8 && data.length >= entries) { // 8-bit entries packed two to a word, as some writers do
            table = new int[entries];
            for (int n = 0; n < entries; n++) table[n] = data[n] & 0xFF;
        } else {
            throw new VolumeException(
                    file, "has a Modality LUT of " + entries + " entries but " + data.length + " bytes of LUT Data");
        }
        return new ModalityLut(first, table, bits);
    }

    VoxelType outputType() {
        return bits <= 8 ? VoxelType.UINT8 : VoxelType.UINT16;
    }

    /** {@code v}'s stored values through the table: a new volume of {@link #outputType}, without a rescale. */
    Volume apply(Volume v) {
        Volume.Builder b = Volume.builder(v.nx(), v.ny(), v.nz(), outputType()).spacing(v.sx(), v.sy(), v.sz());
        ByteBuffer out = b.allocate();
        boolean wide = outputType() == VoxelType.UINT16;
        for (long n = 0; n < v.voxelCount(); n++) {
            long index = Math.max(0, Math.min(table.length - 1, (long) v.stored(n) - first));
            int value = table[(int) index];
            if (wide) out.putShort((short) value);
            else out.put((byte) value);
        }
        return b.build();
    }
}
