package tiger.volume.brick;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.MappedByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.RawExtent;
import tiger.volume.io.ReadOptions;

/**
 * A raw file or raw-encoded NRRD as a one-level brick source, read through memory maps so the file is never
 * loaded whole: the operating system pages in the rows a box touches. The file is mapped in windows of whole rows
 * under 1 GiB each (a mapping holds at most 2 GiB), after its length has been checked against the header; rows are
 * turned little-endian as they are copied. Coarser levels come from {@link HalvedLevels}. Thread-safe: reads use
 * absolute positions only.
 */
public final class MappedRawBrickSource implements BrickSource {
    /** The most bytes one window maps. */
    static final long WINDOW_BYTES = 1L << 30;

    private final RawExtent extent;
    private final long rowBytes;
    private final long rowsPerWindow;
    private final MappedByteBuffer[] windows;

    /**
     * Maps the voxels {@code extent} describes.
     *
     * @param extent where the voxels lie
     * @throws VolumeException naming the file when it is shorter than the header says, a row exceeds a window, or
     *     it cannot be mapped
     */
    public MappedRawBrickSource(RawExtent extent) throws VolumeException {
        this(extent, WINDOW_BYTES);
    }

    /** Maps {@code extent} in windows of at most {@code windowBytes}, small in tests so that boxes cross windows. */
    MappedRawBrickSource(RawExtent extent, long windowBytes) throws VolumeException {
        this.extent = extent;
        Path file = extent.file();
        rowBytes = (long) extent.nx() * extent.type().bytes();
        if (rowBytes > windowBytes) {
            throw new VolumeException(
                    file, "rows of " + rowBytes + " bytes exceed the " + windowBytes + " a memory map window holds");
        }
        rowsPerWindow = windowBytes / rowBytes;
        long rows = (long) extent.ny() * extent.nz();
        try (FileChannel channel = FileChannel.open(file, StandardOpenOption.READ)) {
            long length = channel.size(), need = extent.offset() + extent.byteCount();
            if (length < need) {
                throw new VolumeException(
                        file,
                        "holds " + length + " bytes, but " + extent.nx() + "x" + extent.ny() + "x" + extent.nz()
                                + " " + extent.type().label() + " voxels from byte " + extent.offset() + " need "
                                + need + "; the file is truncated, or its header (or --raw) states the wrong dims or"
                                + " type");
            }
            windows = new MappedByteBuffer[(int) ((rows + rowsPerWindow - 1) / rowsPerWindow)];
            for (int w = 0; w < windows.length; w++) {
                long first = w * rowsPerWindow, count = Math.min(rowsPerWindow, rows - first);
                windows[w] = channel.map(
                        FileChannel.MapMode.READ_ONLY, extent.offset() + first * rowBytes, count * rowBytes);
            }
        } catch (IOException e) {
            throw new VolumeException(file, "cannot map: " + e, e);
        }
    }

    /**
     * Maps {@code path}: a raw file when {@code options} give {@code --raw}, else an NRRD with raw encoding.
     *
     * @param path the raw file or NRRD header
     * @param options the read options; only the raw layout is used
     * @return the source
     * @throws VolumeException naming the file when it is refused or shorter than its header says
     */
    public static MappedRawBrickSource open(Path path, ReadOptions options) throws VolumeException {
        return new MappedRawBrickSource(RawExtent.of(path, options));
    }

    /** {@return where the voxels lie, with the file's spacing} */
    public RawExtent extent() {
        return extent;
    }

    @Override
    public int levelCount() {
        return 1;
    }

    @Override
    public int[] dimensions(int level) {
        checkLevel(level);
        return new int[] {extent.nx(), extent.ny(), extent.nz()};
    }

    @Override
    public double[] scale(int level) {
        checkLevel(level);
        return new double[] {1, 1, 1};
    }

    @Override
    public VoxelType type() {
        return extent.type();
    }

    @Override
    public String location() {
        return extent.file().toString();
    }

    @Override
    public void read(int level, int[] origin, int[] size, ByteBuffer dst) throws VolumeException {
        ClampedBox.read(this, level, origin, size, dst, this::copyRows);
    }

    private void copyRows(int[] lo, int[] n, ByteBuffer out) {
        int voxel = extent.type().bytes(), run = n[0] * voxel, at = out.position();
        for (int z = lo[2]; z < lo[2] + n[2]; z++) {
            for (int y = lo[1]; y < lo[1] + n[1]; y++) {
                long row = y + (long) extent.ny() * z;
                int from = (int) ((row % rowsPerWindow) * rowBytes) + lo[0] * voxel;
                out.put(at, windows[(int) (row / rowsPerWindow)], from, run);
                if (extent.order() == ByteOrder.BIG_ENDIAN) swap(out, at, run, voxel);
                at += run;
            }
        }
        out.position(at);
    }

    /** Reverses the bytes of each voxel of {@code b[at, at + length)}. */
    private static void swap(ByteBuffer b, int at, int length, int voxel) {
        for (int v = at; v < at + length; v += voxel) {
            for (int i = 0, j = voxel - 1; i < j; i++, j--) {
                byte t = b.get(v + i);
                b.put(v + i, b.get(v + j));
                b.put(v + j, t);
            }
        }
    }

    private static void checkLevel(int level) {
        if (level != 0) throw new IndexOutOfBoundsException("a raw file has level 0 only, not " + level);
    }
}
