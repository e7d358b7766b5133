package tiger.render;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import tiger.math.Vec3;
import tiger.volume.brick.BrickKey;
import tiger.volume.brick.BrickLayout;

/**
 * The bricks a view needs, in the order to make them resident: every brick of the coarsest level (the fallback of
 * every sample), then, nearest the eye first, the bricks of each finer level that the {@link LevelOfDetail} asks for
 * somewhere in them, each after the coarser brick holding it, so a capped selection keeps each sample's fallback.
 * A brick of level L is refined into the bricks of level L − 1 it covers when its point nearest the eye wants a finer
 * level than L. GL-free; lengths in the box's frame (the world's for a volume without an affine).
 */
final class BrickSelection {
    private BrickSelection() {}

    /** A brick and its nearest distance from the eye. */
    private record Candidate(BrickKey key, double distance) {}

    /**
     * {@return at most {@code cap} bricks for an eye at {@code eye} in the box's frame, whose half-size is {@code
     * half} and full-grid voxel {@code delta}}
     */
    static List<BrickKey> of(BrickLayout layout, Vec3 half, Vec3 eye, double delta, LevelOfDetail lod, int cap) {
        int coarsest = layout.levelCount() - 1;
        List<Candidate> roots = new ArrayList<>(), finer = new ArrayList<>();
        for (int i = 0; i < layout.brickCount(coarsest); i++) {
            roots.add(candidate(layout, layout.key(coarsest, i), half, eye));
        }
        List<Candidate> open = new ArrayList<>(roots);
        while (!open.isEmpty()) {
            Candidate c = open.remove(open.size() - 1);
            int level = c.key().level();
            if (level == 0 || lod.level(c.distance(), delta, coarsest) >= level) continue;
            for (BrickKey child : children(layout, c.key())) {
                Candidate k = candidate(layout, child, half, eye);
                finer.add(k);
                open.add(k);
            }
        }
        // a child lies inside its parent, so it is never nearer: by distance, coarser first at ties, parents lead
        finer.sort(Comparator.comparingDouble(Candidate::distance)
                .thenComparing(c -> -c.key().level()));
        List<BrickKey> out = new ArrayList<>();
        for (Candidate c : roots) out.add(c.key());
        for (Candidate c : finer) {
            if (out.size() >= cap) break;
            out.add(c.key());
        }
        return out.size() > cap ? out.subList(0, cap) : out;
    }

    /** The bricks of the next finer level whose texture-coordinate ranges overlap {@code key}'s. */
    static List<BrickKey> children(BrickLayout layout, BrickKey key) {
        int[] lo = new int[3], hi = new int[3];
        int[] m = layout.dimensions(key.level() - 1);
        for (int a = 0; a < 3; a++) {
            double[] p = range(layout, key, a);
            lo[a] = layout.brickAt(key.level() - 1, a, p[0] * m[a] - 0.5);
            hi[a] = layout.brickAt(key.level() - 1, a, Math.nextDown(p[1] * m[a]) - 0.5);
        }
        List<BrickKey> out = new ArrayList<>();
        for (int z = lo[2]; z <= hi[2]; z++)
            for (int y = lo[1]; y <= hi[1]; y++)
                for (int x = lo[0]; x <= hi[0]; x++) out.add(new BrickKey(key.level() - 1, x, y, z));
        return out;
    }

    /** The texture coordinates {@code {p0, p1}} of the voxels {@code key} holds along {@code axis}. */
    private static double[] range(BrickLayout layout, BrickKey key, int axis) {
        int b = axis == 0 ? key.x() : axis == 1 ? key.y() : key.z();
        int n = layout.dimensions(key.level())[axis], p = layout.payload(axis);
        return new double[] {(double) b * p / n, Math.min(1, (double) (b + 1) * p / n)};
    }

    /** The brick with the distance from {@code eye} to its nearest point in the box's frame. */
    private static Candidate candidate(BrickLayout layout, BrickKey key, Vec3 half, Vec3 eye) {
        double sum = 0;
        for (int a = 0; a < 3; a++) {
            double[] p = range(layout, key, a);
            double lo = (2 * p[0] - 1) * half.get(a), hi = (2 * p[1] - 1) * half.get(a);
            double e = eye.get(a), gap = e < lo ? lo - e : e > hi ? e - hi : 0;
            sum += gap * gap;
        }
        return new Candidate(key, Math.sqrt(sum));
    }
}
