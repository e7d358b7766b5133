package tiger.bench;

import java.util.List;
import java.util.stream.IntStream;
import tiger.render.RayStatistics;

/**
 * The timed frames of one arm over an orbit, and what its rays did at each position (samples taken, empty-space
 * leaps), which is the same in every repetition: sampling is deterministic.
 */
public record Measurement(Arm arm, Orbit orbit, List<Frame> frames, List<RayStatistics> statisticsPerPosition) {
    /** One timed frame: at which orbit position, in which repetition, and how long it took. */
    public record Frame(int position, int repetition, FrameTime time) {}

    /** Every frame's time in ms. */
    public double[] ms() {
        return frames.stream().mapToDouble(f -> f.time().ms()).toArray();
    }

    public Spread spread() {
        return Spread.of(ms());
    }

    /** The spread of the wall times to glFinish, for comparisons with tools that only time the wall clock. */
    public Spread wallSpread() {
        return Spread.of(frames.stream().mapToDouble(f -> f.time().wallMs()).toArray());
    }

    /** The median frame time at each orbit position: the values a paired test pairs by position. */
    public double[] medianPerPosition() {
        return IntStream.range(0, orbit.size())
                .mapToDouble(p -> Spread.of(frames.stream()
                                .filter(f -> f.position() == p)
                                .mapToDouble(f -> f.time().ms())
                                .toArray())
                        .median())
                .toArray();
    }

    /** Samples per frame, averaged over the orbit. */
    public double meanSamples() {
        return statisticsPerPosition.stream()
                .mapToLong(RayStatistics::samples)
                .average()
                .orElseThrow();
    }

    /** Samples per ray averaged over every pixel's ray (rays that miss the box count as 0). */
    public double samplesPerRay() {
        return meanSamples() / ((double) arm.settings().width() * arm.settings().height());
    }
}
