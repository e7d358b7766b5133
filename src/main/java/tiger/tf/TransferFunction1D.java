package tiger.tf;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.IntStream;
import tiger.math.Rgba;

/**
 * A 1D transfer function: control points over normalized value, each channel linear between neighbouring points
 * and constant beyond the outermost ones. At a point's position the TF is exactly that point's colour; where
 * points share a position (a step) the last of them in position order holds from there on.
 *
 * <p>The list order is the editor's, not the positions': a thumb keeps its index while it is dragged past others,
 * so an index names a thumb across edits. Evaluation orders points by position, ties in list order.
 */
public final class TransferFunction1D implements TransferFunction {
    private final List<ControlPoint> points;
    /** Indices into {@link #points} by ascending position; stable, so ties keep list order. */
    private final int[] order;

    /**
     * @param points at least one control point, in the editor's order
     */
    public TransferFunction1D(List<ControlPoint> points) {
        this.points = List.copyOf(points);
        if (this.points.isEmpty())
            throw new IllegalArgumentException("a 1D transfer function needs at least one control point");
        order = IntStream.range(0, this.points.size())
                .boxed()
                .sorted(Comparator.comparingDouble(i -> this.points.get(i).position()))
                .mapToInt(Integer::intValue)
                .toArray();
    }

    /**
     * {@return a TF of {@code points}}
     * @param points the control points, at least one
     */
    public static TransferFunction1D of(ControlPoint... points) {
        return new TransferFunction1D(List.of(points));
    }

    /** {@return the control points in the editor's order} */
    public List<ControlPoint> points() {
        return points;
    }

    /** {@return how many control points there are} */
    public int size() {
        return points.size();
    }

    /**
     * {@return control point {@code index} in the editor's order}
     * @param index from 0
     */
    public ControlPoint point(int index) {
        return points.get(index);
    }

    /** {@return the point indices ordered by position, ties in list order: the order thumbs lie along the slider} */
    public int[] indicesByPosition() {
        return order.clone();
    }

    /**
     * This TF with the point at {@code index} replaced; the point keeps its index wherever it moves.
     * @param index the point's index
     * @param point the replacement
     * @return the changed TF
     */
    public TransferFunction1D withPoint(int index, ControlPoint point) {
        List<ControlPoint> changed = new ArrayList<>(points);
        changed.set(index, point);
        return new TransferFunction1D(changed);
    }

    /**
     * This TF with {@code point} added as the last index, {@link #size()}.
     * @param point the new point
     * @return the changed TF
     */
    public TransferFunction1D withAddedPoint(ControlPoint point) {
        List<ControlPoint> changed = new ArrayList<>(points);
        changed.add(point);
        return new TransferFunction1D(changed);
    }

    /**
     * This TF without the point at {@code index}; later points move down one index. The last point cannot go.
     * @param index the point's index
     * @return the changed TF
     */
    public TransferFunction1D withoutPoint(int index) {
        if (points.size() == 1)
            throw new IllegalStateException("a 1D transfer function keeps at least one control point");
        List<ControlPoint> changed = new ArrayList<>(points);
        changed.remove(index);
        return new TransferFunction1D(changed);
    }

    @Override
    public boolean usesGradient() {
        return false;
    }

    @Override
    public Rgba evaluate(double value, double gradient) {
        return evaluate(value);
    }

    /**
     * The colour at normalized value {@code value}.
     * @param value the normalized value
     * @return straight colour and opacity per reference step
     */
    public Rgba evaluate(double value) {
        int after = countAtOrBelow(value);
        if (after == 0) return byRank(0).colour();
        if (after == order.length) return byRank(order.length - 1).colour();
        ControlPoint a = byRank(after - 1), b = byRank(after);
        double t = (value - a.position()) / (b.position() - a.position());
        Rgba ca = a.colour(), cb = b.colour();
        return new Rgba(
                lerp(ca.r(), cb.r(), t), lerp(ca.g(), cb.g(), t), lerp(ca.b(), cb.b(), t), lerp(ca.a(), cb.a(), t));
    }

    private ControlPoint byRank(int rank) {
        return points.get(order[rank]);
    }

    /** How many points lie at or below {@code value}; the point of that rank is the first one above it. */
    private int countAtOrBelow(double value) {
        int lo = 0, hi = order.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (byRank(mid).position() <= value) lo = mid + 1;
            else hi = mid;
        }
        return lo;
    }

    /** Exact at {@code t = 0}; clamped because rounding may step past [0, 1], which a TF table must not. */
    private static double lerp(double a, double b, double t) {
        double x = a + (b - a) * t;
        return x < 0 ? 0 : (x > 1 ? 1 : x);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof TransferFunction1D t && t.points.equals(points);
    }

    @Override
    public int hashCode() {
        return points.hashCode();
    }

    @Override
    public String toString() {
        return "TransferFunction1D" + points;
    }
}
