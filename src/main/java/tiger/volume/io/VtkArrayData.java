package tiger.volume.io;

import java.io.ByteArrayInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import tiger.volume.VolumeException;

/**
 * The binary encoding of one VTK XML data array: a header of UInt32 or UInt64 words, then the bytes, raw or base64.
 * Uncompressed, the header is the byte count; zlib-compressed, it is the block table: block count, block size, size
 * of the last block (0: a full one) and each block's compressed size, and the blocks are zlib streams in turn.
 */
final class VtkArrayData {
    private final Path file;
    private final boolean base64, compressed;
    private final int wordBytes;
    private final ByteOrder order;

    /**
     * @param wordBytes 4 for {@code header_type="UInt32"}, 8 for {@code UInt64}
     * @param order     the file's byte order, of header words and data alike
     */
    VtkArrayData(Path file, boolean base64, boolean compressed, int wordBytes, ByteOrder order) {
        this.file = file;
        this.base64 = base64;
        this.compressed = compressed;
        this.wordBytes = wordBytes;
        this.order = order;
    }

    /**
     * Reads the array that {@code in} starts at into a new volume of {@code grid}, once its header has been
     * checked against the grid and against the {@code available} bytes left in the file.
     */
    VoxelSink read(InputStream in, long available, VoxelGrid grid, ReadOptions options) throws VolumeException {
        Base64Text text = base64 ? new Base64Text(in) : null;
        long encodedAvailable = base64 ? available / 4 * 3 : available;
        try {
            if (!compressed) {
                long count = words(text, in, 1)[0];
                check(
                        count == grid.byteCount(),
                        "array holds " + count + " bytes where its extent needs " + grid.byteCount() + " (" + grid
                                + ")");
                check(
                        count <= encodedAvailable,
                        "array claims " + count + " bytes, more than are left in the file (truncated?)");
                VoxelSink sink = VoxelSink.allocate(file, grid, options);
                sink.read(base64 ? text.decodedRest() : in, count, order, file);
                return sink;
            }
            long[] table = words(text, in, 3);
            long blocks = table[0], blockSize = table[1], lastSize = table[2] == 0 ? blockSize : table[2];
            check(
                    blocks > 0
                            && blocks <= Math.min(encodedAvailable, Integer.MAX_VALUE) / Long.BYTES
                            && blockSize > 0
                            && blockSize <= VoxelGrid.MAX_BYTES
                            && lastSize <= blockSize,
                    "compression header (" + blocks + " blocks of " + blockSize + " bytes) is invalid");
            long decoded = (blocks - 1) * blockSize + lastSize;
            check(
                    decoded == grid.byteCount(),
                    "compressed array decodes to " + decoded + " bytes where its extent needs " + grid.byteCount()
                            + " (" + grid + ")");
            long[] packed = words(text, in, (int) blocks);
            long total = 0;
            for (long size : packed) {
                check(size >= 0 && size <= VoxelGrid.MAX_BYTES, "compressed block size " + size + " is invalid");
                total += size;
            }
            check(
                    total <= encodedAvailable,
                    "compressed blocks claim " + total + " bytes, more than are left in the file (truncated?)");
            check(
                    grid.byteCount() <= Compression.ZLIB.maxDecoded(total),
                    "compressed blocks are too small for " + grid);
            VoxelSink sink = VoxelSink.allocate(file, grid, options);
            InputStream body = base64 ? text.decodedRest() : in;
            for (int b = 0; b < blocks; b++) {
                byte[] block = body.readNBytes((int) packed[b]);
                if (block.length < packed[b]) throw new EOFException("compressed block " + b + " is cut short");
                try (InputStream inflated = Compression.ZLIB.decode(new ByteArrayInputStream(block))) {
                    sink.read(inflated, b == blocks - 1 ? lastSize : blockSize, order, file);
                }
            }
            return sink;
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }

    /** The next {@code count} header words; as one base64 unit when the data is base64. */
    private long[] words(Base64Text text, InputStream raw, int count) throws IOException, VolumeException {
        int bytes = count * wordBytes;
        byte[] encoded = text != null ? text.decodeUnit(bytes) : raw.readNBytes(bytes);
        if (encoded.length < bytes) throw new EOFException("file ends inside an array header");
        ByteBuffer header = ByteBuffer.wrap(encoded).order(order);
        long[] words = new long[count];
        for (int n = 0; n < count; n++) {
            words[n] = wordBytes == 4 ? header.getInt(n * 4) & 0xFFFFFFFFL : header.getLong(n * 8);
            check(words[n] >= 0, "array header word " + words[n] + " is negative");
        }
        return words;
    }

    private void check(boolean condition, String problem) throws VolumeException {
        if (!condition) throw new VolumeException(file, problem);
    }
}
