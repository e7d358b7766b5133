package tiger.ui;

import tiger.render.RenderSettings;

/**
 * The cheaper settings of a progressive view's frames, adapted to measured frame times so that an interactive
 * frame holds a time budget: fewer pixels first (down to {@link #MIN_SCALE} of each side), then a longer step (up
 * to {@link #MAX_STEP_FACTOR} times), then fewer pixels again (down to {@link #SMALLEST_SCALE}). An interactive
 * frame's time is modelled as proportional to the square root of its pixels over its step, with the factor smoothed
 * over the frames measured, final ones included. On llvmpipe a frame of fewer, sparser rays costs more per ray (its
 * rays share fewer texture reads): measured on the engine, CThead and the bunny from 16² to 640², the time grew with
 * the pixels to the power 0.37–0.7 and fell with the step to the power 0.37–0.6. A model proportional to pixels over
 * step shrank a frame too little, so its frames overran the budget for many frames of a drag, and it took a resting
 * final frame for a cheap one (its first interactive frame after a rest overran 1.7–5-fold). A GPU's cost closer to
 * proportional only makes the first shrink deeper than needed; each measurement corrects the next frame. Final frames
 * have a model of their own: the rays of their bands of rows ({@link #tileRows}), at the full density, so in
 * proportion to their rows; its cost also says whether a refining stage pays. Render thread only; public so that a
 * benchmark renders the view's frames without the view.
 */
public final class FrameBudget {
    /** The default budget on the CPU rasterizer: 20 frames per second. */
    public static final double DEFAULT_MS = 50;

    static final double MIN_SCALE = 1 / 8.0;
    static final double MAX_STEP_FACTOR = 8;
    /**
     * The side a frame shrinks to once the step is {@link #MAX_STEP_FACTOR} times as long: a volume as large as the
     * bunny (512²×361) still took 55–100 ms a frame at 80² of a 640² view and 8 times the step, on the development
     * machine during a TF drag.
     */
    static final double SMALLEST_SCALE = 1 / 16.0;
    /** The weight of the newest measurement: a camera turn changes the cost within a few frames. */
    private static final double SMOOTHING = 0.5;
    /** A final frame's band has at least this many rows: each draw and wait has a cost of its own. */
    static final int MIN_TILE_ROWS = 16;
    /** The bands of a final frame before any was measured: the first final frame checks a few times too. */
    private static final int FIRST_TILES = 4;
    /**
     * A refining stage is rendered when the final frame is predicted to take this many budgets (2 s at the default):
     * the stage has a quarter of the final's rays, but on llvmpipe those sparser rays cost it 0.4-0.5 of the final
     * (the bunny's 1.0-1.4 s finals: 1.56-1.83 s from the last event to the exact image with the stage, 1.07 s
     * without), which pays only where the exact image is far off.
     */
    static final double REFINE_AFTER_BUDGETS = 40;
    /**
     * The share of the budget that the first interactive frame after a final one is given. Its time is predicted from
     * final frames, which ran alone, while the input that starts an interaction brings work of its own beside the
     * frames: on the CPU rasterizer the editor's paints during a TF drag, which the event thread's higher priority
     * puts first. The engine's first TF drag frames took 65, 39 and 63 ms of a 50 ms budget (three drags), and in a
     * slower hour they were on screen 101-149 ms after the first event in four drags of five. Later frames are
     * predicted from the interaction's own.
     */
    static final double FIRST_FRAME_SHARE = 0.5;

    private final double budgetMs;
    private double msPerUnit = Double.NaN;
    private double finalMsPerUnit = Double.NaN; // the final frames' rays alone, measured band by band

    /**
     * A budget of {@code budgetMs} per frame, with nothing measured yet.
     * @param budgetMs the milliseconds an interactive frame may take
     * @throws IllegalArgumentException when it is not a positive, finite number
     */
    public FrameBudget(double budgetMs) {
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

    /**
     * {@return the settings of an interactive frame of {@code full}: {@code full} itself when that already fits the
     * budget}
     * @param full the settings of the exact frame
     */
    public RenderSettings interactive(RenderSettings full) {
        return interactive(full, budgetMs);
    }

    /**
     * {@return the settings of the first interactive frame after a final one: as {@link #interactive}, within
     * {@link #FIRST_FRAME_SHARE} of the budget}
     * @param full the settings of the exact frame
     */
    public RenderSettings firstInteractive(RenderSettings full) {
        return interactive(full, FIRST_FRAME_SHARE * budgetMs);
    }

    private RenderSettings interactive(RenderSettings full, double withinMs) {
        // nothing measured, so nothing known of the cost (a store just opened): the fewest pixels before the budget
        // thins them further, at the longest step. A quarter of each side at the full step took 0.36-0.71 s on the
        // 64 GiB store at 640x480; the next frame is sized from this one.
        if (Double.isNaN(msPerUnit)) return scaled(full, MIN_SCALE, MAX_STEP_FACTOR);
        double predicted = msPerUnit * frameUnits(full.width(), full.height(), full.step());
        if (predicted <= withinMs) return full;
        double scale = withinMs / predicted;
        if (scale >= MIN_SCALE) return scaled(full, scale, 1);
        // a longer step only once the fewest pixels are not cheap enough, and fewer again once it is the longest
        double stepFactor = Math.min(MAX_STEP_FACTOR, Math.pow(predicted * MIN_SCALE / withinMs, 2));
        double side = Math.max(SMALLEST_SCALE, withinMs * Math.sqrt(stepFactor) / predicted);
        return scaled(full, Math.min(MIN_SCALE, side), stepFactor);
    }

    /**
     * A refining stage before the final frame of {@code full}: half the side at the full step, when the final frame
     * is predicted to take {@link #REFINE_AFTER_BUDGETS} budgets or more; otherwise null (the next stage is the final
     * one).
     */
    RenderSettings refining(RenderSettings full) {
        double predicted = finalMsPerUnit * rays(full.width(), full.height(), full.step());
        return predicted >= REFINE_AFTER_BUDGETS * budgetMs ? scaled(full, 0.5, 1) : null;
    }

    /**
     * {@return the rows of a band of {@code full}'s final frame predicted to take one budget, from the final frames
     * measured (else the interactive ones'), {@link #MIN_TILE_ROWS} at least and the frame's height at most}
     * @param full the settings of the final frame
     */
    public int tileRows(RenderSettings full) {
        double msPerRow = !Double.isNaN(finalMsPerUnit)
                ? finalMsPerUnit * rays(full.width(), 1, full.step())
                : msPerUnit * frameUnits(full.width(), full.height(), full.step()) / full.height();
        double rows = Double.isNaN(msPerRow) ? Math.ceil(full.height() / (double) FIRST_TILES) : budgetMs / msPerRow;
        return (int) Math.max(MIN_TILE_ROWS, Math.min(full.height(), Math.floor(rows)));
    }

    /**
     * Takes into the model the time of a final frame's bands, {@code rows} rows of {@code full} together (their rays
     * only): a frame's whole, so that the sparse rows at its edges and the dense ones between weigh as in the next.
     * @param full the settings of the final frame
     * @param rows the rows rendered
     * @param ms their time
     */
    public void measuredBands(RenderSettings full, int rows, double ms) {
        double unit = ms / rays(full.width(), rows, full.step());
        finalMsPerUnit = Double.isNaN(finalMsPerUnit) ? unit : SMOOTHING * unit + (1 - SMOOTHING) * finalMsPerUnit;
    }

    /**
     * Takes the time of a frame rendered with {@code rendered} into the model.
     * @param rendered the settings the frame was rendered with
     * @param ms its time, to the image shown
     */
    public void measured(RenderSettings rendered, double ms) {
        double unit = ms / frameUnits(rendered.width(), rendered.height(), rendered.step());
        msPerUnit = Double.isNaN(msPerUnit) ? unit : SMOOTHING * unit + (1 - SMOOTHING) * msPerUnit;
    }

    /** The interactive model's measure of a frame: the square root of its pixels over its step. */
    private static double frameUnits(int width, int height, double step) {
        return Math.sqrt(width * (double) height / step);
    }

    /** The final model's measure of rows at the full density: their rays over the step. */
    private static double rays(int width, int height, double step) {
        return (double) width * height / step;
    }

    private static RenderSettings scaled(RenderSettings full, double scale, double stepFactor) {
        int w = Math.max(1, (int) Math.round(full.width() * scale)),
                h = Math.max(1, (int) Math.round(full.height() * scale));
        return full.toBuilder().size(w, h).step(full.step() * stepFactor).build();
    }
}
