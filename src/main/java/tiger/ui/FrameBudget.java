package tiger.ui;

import tiger.render.RenderSettings;

/**
 * The cheaper settings of a progressive view's frames, adapted to measured frame times so that an interactive
 * frame holds a time budget: fewer pixels first (down to {@link #MIN_SCALE} of each side), then a longer step (up
 * to {@link #MAX_STEP_FACTOR} times). A frame's time is modelled as proportional to its pixels over its step, with
 * the factor smoothed over the frames measured, final ones included; the model is rough (empty space, early ray
 * termination and readback do not scale so), so each measurement corrects the next frame. On llvmpipe a small
 * frame costs far more per pixel than a large one (CThead, 80² of a 640² view: 70–140 ms at twice the step, 18–30
 * ms at 8 times, on a loaded machine), which is why the step may grow 8-fold. Render thread only.
 */
final class FrameBudget {
    /** The default budget on the CPU rasterizer: 20 frames per second. */
    static final double DEFAULT_MS = 50;

    static final double MIN_SCALE = 1 / 8.0;
    static final double MAX_STEP_FACTOR = 8;
    /** The side of the first interactive frame, before any frame was measured. */
    private static final double FIRST_SCALE = 1 / 4.0;
    /** The weight of the newest measurement: a camera turn changes the cost within a few frames. */
    private static final double SMOOTHING = 0.5;

    private final double budgetMs;
    private double msPerUnit = Double.NaN;

    FrameBudget(double budgetMs) {
        this.budgetMs = requireValid(budgetMs);
    }

    /** {@code ms} if it is a usable budget, else an error saying what is wrong. */
    static double requireValid(double ms) {
        if (!(ms > 0) || Double.isInfinite(ms)) {
            throw new IllegalArgumentException("the frame budget must be a positive number of milliseconds, got " + ms);
        }
        return ms;
    }

    double budgetMs() {
        return budgetMs;
    }

    /** The settings of an interactive frame of {@code full}: {@code full} itself when that already fits the budget. */
    RenderSettings interactive(RenderSettings full) {
        if (Double.isNaN(msPerUnit)) return scaled(full, FIRST_SCALE, 1);
        double predicted = msPerUnit * units(full.width(), full.height(), full.step());
        if (predicted <= budgetMs) return full;
        double scale = Math.max(MIN_SCALE, Math.sqrt(budgetMs / predicted));
        // a longer step only once the fewest pixels are not cheap enough
        double stepFactor =
                scale > MIN_SCALE ? 1 : Math.min(MAX_STEP_FACTOR, Math.max(1, predicted * scale * scale / budgetMs));
        return scaled(full, scale, stepFactor);
    }

    /**
     * A refining stage between {@code interactive} and {@code full}: half the side at the full step, when the
     * interactive frame was smaller than that; otherwise null (the next stage is the final one).
     */
    RenderSettings refining(RenderSettings full, RenderSettings interactive) {
        return interactive.width() * 2 < full.width() ? scaled(full, 0.5, 1) : null;
    }

    /** Takes the time of a frame rendered with {@code rendered} into the model. */
    void measured(RenderSettings rendered, double ms) {
        double unit = ms / units(rendered.width(), rendered.height(), rendered.step());
        msPerUnit = Double.isNaN(msPerUnit) ? unit : SMOOTHING * unit + (1 - SMOOTHING) * msPerUnit;
    }

    private static double units(int width, int height, double step) {
        return (double) width * height / step;
    }

    private static RenderSettings scaled(RenderSettings full, double scale, double stepFactor) {
        int w = Math.max(1, (int) Math.round(full.width() * scale)),
                h = Math.max(1, (int) Math.round(full.height() * scale));
        return full.toBuilder().size(w, h).step(full.step() * stepFactor).build();
    }
}
