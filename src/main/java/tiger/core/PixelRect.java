package tiger.core;

/**
 * A rectangle of a target's pixels in GL window coordinates (origin at the bottom left), as {@code glScissor} takes
 * it; a pass with one draws only there.
 *
 * @param x the first column
 * @param y the first row from the bottom
 * @param width the columns, 0 or more
 * @param height the rows, 0 or more
 */
public record PixelRect(int x, int y, int width, int height) {
    /**
     * Checks that the rectangle is not negative in size.
     * @param x the first column
     * @param y the first row from the bottom
     * @param width the columns, 0 or more
     * @param height the rows, 0 or more
     */
    public PixelRect {
        if (width < 0 || height < 0) throw new IllegalArgumentException("a pixel rectangle of " + width + "x" + height);
    }

    /** {@return whether the rectangle holds no pixel} */
    public boolean isEmpty() {
        return width == 0 || height == 0;
    }

    /**
     * {@return whether this rectangle covers every pixel of a {@code w}×{@code h} target}
     * @param w the target's width
     * @param h the target's height
     */
    public boolean covers(int w, int h) {
        return x <= 0 && y <= 0 && x + width >= w && y + height >= h;
    }

    /**
     * {@return the pixels in both rectangles; an empty rectangle when they do not meet}
     * @param other the other rectangle
     */
    public PixelRect intersection(PixelRect other) {
        int x0 = Math.max(x, other.x), y0 = Math.max(y, other.y);
        int x1 = Math.min(x + width, other.x + other.width), y1 = Math.min(y + height, other.y + other.height);
        return new PixelRect(x0, y0, Math.max(0, x1 - x0), Math.max(0, y1 - y0));
    }
}
