package tiger.render;

import com.jogamp.opengl.GL3ES3;
import tiger.core.PixelRect;

/**
 * A final frame rendered in bands of rows from the top, each finished before the caller hears of it, so that a
 * caller can decide between bands whether the frame is still wanted. Bands that cover the image leave the pixels of
 * one {@link VolumeRenderer#render} of the same settings, bit for bit: each ray is its own pixel's.
 */
public final class RowBands {
    /** Hears each band once it is drawn. */
    public interface AfterBand {
        /**
         * @param rowsDone the rows drawn so far, this band's included
         * @return whether to go on with the next band
         */
        boolean drawn(int rowsDone);
    }

    private RowBands() {}

    /**
     * Renders {@code s} with {@code renderer} in bands of {@code rows} rows, waiting for each ({@code glFinish})
     * before {@code after}; stops when every row is drawn or {@code after} says to.
     * @param gl the context's GL, current on this thread
     * @param renderer the renderer
     * @param s the settings
     * @param rows the rows a band holds, at least 1
     * @param after told of each band drawn
     * @return the rows drawn: {@code s.height()} unless stopped
     */
    public static int render(GL3ES3 gl, VolumeRenderer renderer, RenderSettings s, int rows, AfterBand after) {
        int w = s.width(), h = s.height(), top = 0;
        while (top < h) {
            int n = Math.min(rows, h - top);
            renderer.render(gl, s, new PixelRect(0, h - top - n, w, n));
            gl.glFinish(); // the band is drawn: a newer request now waits one band at most
            top += n;
            if (!after.drawn(top)) break;
        }
        return top;
    }
}
