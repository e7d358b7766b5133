package tiger.ui;

/** Which image of a progressive view a frame is (docs/rendering.md section 9). */
public enum FrameStage {
    /** A cheap image held to the frame budget while the input changes: fewer pixels, then a longer step. */
    INTERACTIVE("interactive"),
    /**
     * A better image on the way to the exact one, once the input rests: fewer pixels first, or a streamed frame that
     * lacked bricks still on their way.
     */
    REFINING("refining"),
    /** The one-shot render of the frame's settings, bit for bit. */
    FINAL("final");

    private final String label;

    FrameStage(String label) {
        this.label = label;
    }

    /** {@return a lower-case word for a status line} */
    public String label() {
        return label;
    }
}
