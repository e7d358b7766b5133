package tiger.volume.io;

import java.nio.file.Path;
import tiger.volume.VolumeException;

/** The time point of a 4D file that {@link ReadOptions#frame} picks, checked against how many the file holds. */
final class TimePoints {
    private TimePoints() {}

    /**
     * @param points the time points the header says the file holds (at least 1)
     * @return {@code t}
     * @throws VolumeException naming the file and the --frame values it takes when {@code t} is past the last
     */
    static long pick(Path path, long points, int t) throws VolumeException {
        if (t >= points) {
            throw new VolumeException(
                    path, "holds " + points + " time point(s); --frame takes 0 to " + (points - 1) + ", not " + t);
        }
        return t;
    }
}
