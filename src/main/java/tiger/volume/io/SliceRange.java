package tiger.volume.io;

/** The first and last index, both included, of a slice series's file names. */
public record SliceRange(int first, int last) {
    /**
     * Checks that the range is not empty.
     * @param first the first index
     * @param last the last index, at least {@code first}
     */
    public SliceRange {
        if (last < first) throw new IllegalArgumentException("slice range " + first + ".." + last + " is empty");
    }
}
