package tiger.ui;

import java.awt.image.BufferedImage;
import java.util.Locale;
import tiger.math.Mat4;
import tiger.render.RenderSettings;
import tiger.volume.Volume;

/**
 * A frame a {@link VolumeView} shows, with everything it was rendered from, so that no picture is ever taken for
 * another one: the volume, the model matrix and the settings it shows ({@code settings}, at the view's size), and
 * the settings the ray caster actually ran ({@code rendered}: equal to {@code settings} for a {@link FrameStage#FINAL}
 * frame, smaller or with a longer step before). The image is the display's 8-bit RGB; do not modify it.
 *
 * @param image the picture
 * @param volume the volume shown (of a streamed store, the small volume of its coarsest level the panels show)
 * @param model the box's model matrix
 * @param settings the settings the frame shows, at the view's size
 * @param rendered the settings the ray caster ran
 * @param stage which image of a progressive view it is
 * @param milliseconds the frame's time on the render thread: ray casting, upsampling and readback
 * @param streaming where a streamed store's bricks stood for this frame, or null for a volume in memory
 */
public record ViewFrame(
        BufferedImage image,
        Volume volume,
        Mat4 model,
        RenderSettings settings,
        RenderSettings rendered,
        FrameStage stage,
        double milliseconds,
        StreamState streaming) {
    /** {@return the share of the shown pixels that were ray cast, in (0, 1]} */
    public double pixelFraction() {
        return (double) rendered.width() * rendered.height() / ((double) settings.width() * settings.height());
    }

    /** {@return the stage and, before the final one, how it was made cheaper; for a status line} */
    public String describe() {
        if (stage == FrameStage.FINAL) return stage.label();
        String s =
                String.format(Locale.ROOT, "%s, %d%% of the pixels", stage.label(), Math.round(100 * pixelFraction()));
        double stepFactor = rendered.step() / settings.step();
        return stepFactor > 1 ? s + String.format(Locale.ROOT, ", step x%.1f", stepFactor) : s;
    }
}
