/**
 * Reading volumes from files: {@link tiger.volume.io.Volumes#read} picks a reader by magic bytes, name and
 * {@link tiger.volume.io.ReadOptions}, and returns a {@link tiger.volume.Volume} or throws a
 * {@link tiger.volume.VolumeException} naming the file and what is wrong with it.
 *
 * <p>Each format is one {@code VolumeReader}. Most only parse their header into a {@code VoxelSource} (grid, byte
 * order, the files holding the voxels, rescale), which checks every claim against the files' sizes before it
 * allocates and then reads the voxels straight into the volume's buffer through a {@code VoxelSink}; formats with
 * their own encoding (run-length SLC, VTK XML blocks, images) fill a {@code VoxelSink} themselves. A new format is a
 * new reader added to the list in {@code Volumes}.
 *
 * <p>Reads run on the caller's thread, report progress to the options' listener and stop with a
 * {@link java.util.concurrent.CancellationException} when cancelled; nothing of a failed read is kept.
 */
package tiger.volume.io;
