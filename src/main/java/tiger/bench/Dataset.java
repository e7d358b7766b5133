package tiger.bench;

import java.nio.file.Path;
import tiger.volume.Volume;

/**
 * A volume a study runs on.
 *
 * @param name   the short name tables, files and plots use (the folder name under {@code datasets/})
 * @param volume the voxels
 * @param file   what it was read from, or null for a generated volume (peers read the same file)
 * @param origin where it comes from, as the datasets' README credits it
 */
public record Dataset(String name, Volume volume, Path file, String origin) {}
