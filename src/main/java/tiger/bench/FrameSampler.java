package tiger.bench;

import com.jogamp.opengl.GL3ES3;
import java.util.ArrayList;
import java.util.List;
import tiger.math.Camera;
import tiger.render.RayStatistics;
import tiger.render.RenderSettings;

/**
 * Measures arms the way every study does: first each arm's warm-up frames, untimed; then repetitions of the orbit,
 * all arms at each position before the next, in an order that alternates from position to position, so that
 * drift of the machine (others' jobs, clocks) falls on every arm alike and pairs are taken moments apart. Each
 * timed frame runs all its passes ({@code invalidate}) without counting its rays, as an interactive frame; the ray
 * statistics come from an untimed frame that counts them, after each position's timed frame of the first repetition.
 * Runs on the GL thread.
 */
public final class FrameSampler {
    private final FrameClock clock;
    private final int warmUp, repetitions;

    public FrameSampler(FrameClock clock, int warmUp, int repetitions) {
        if (warmUp < 0 || repetitions < 1) {
            throw new IllegalArgumentException(
                    "need warm-up ≥ 0 and repetitions ≥ 1, got " + warmUp + ", " + repetitions);
        }
        this.clock = clock;
        this.warmUp = warmUp;
        this.repetitions = repetitions;
    }

    /** Measures one arm. */
    public Measurement measure(GL3ES3 gl, Orbit orbit, Arm arm) {
        return measure(gl, orbit, List.of(arm)).get(0);
    }

    /** Measures {@code arms} interleaved; the result is in the order of {@code arms}. */
    public List<Measurement> measure(GL3ES3 gl, Orbit orbit, List<Arm> arms) {
        for (Arm arm : arms) {
            for (int w = 0; w < warmUp; w++) {
                render(gl, arm, at(arm, orbit.camera(w % orbit.size())));
                gl.glFinish();
            }
        }
        List<List<Measurement.Frame>> frames = new ArrayList<>();
        List<List<RayStatistics>> statistics = new ArrayList<>();
        for (int a = 0; a < arms.size(); a++) {
            frames.add(new ArrayList<>());
            statistics.add(new ArrayList<>());
        }
        for (int r = 0; r < repetitions; r++) {
            for (int p = 0; p < orbit.size(); p++) {
                boolean reversed = (p + r) % 2 == 1;
                for (int i = 0; i < arms.size(); i++) {
                    int a = reversed ? arms.size() - 1 - i : i;
                    Arm arm = arms.get(a);
                    RenderSettings settings = at(arm, orbit.camera(p));
                    FrameTime time = clock.time(gl, () -> render(gl, arm, settings));
                    frames.get(a).add(new Measurement.Frame(p, r, time));
                    if (r == 0) statistics.get(a).add(arm.renderer().countedFrame(gl, settings));
                }
            }
        }
        List<Measurement> result = new ArrayList<>(arms.size());
        for (int a = 0; a < arms.size(); a++) {
            result.add(new Measurement(arms.get(a), orbit, List.copyOf(frames.get(a)), List.copyOf(statistics.get(a))));
        }
        return result;
    }

    private static RenderSettings at(Arm arm, Camera camera) {
        return arm.settings().toBuilder().camera(camera).build();
    }

    private static void render(GL3ES3 gl, Arm arm, RenderSettings settings) {
        arm.renderer().invalidate();
        arm.renderer().render(gl, settings);
    }
}
