package tiger.volume;

import tiger.math.Mat4;

/**
 * The same anatomy stored another way, for the orientation tests (docs/rendering.md section 7): the voxel axes
 * permuted and reversed, and the affine updated so that every voxel stays where it was in the patient.
 */
public final class ReorderedVolumes {
    private ReorderedVolumes() {}

    /**
     * Stores {@code v}'s voxels with new axis {@code a} running along old axis {@code axes[a]}, backwards where
     * {@code reversed[a]}; the affine is {@code v}'s times the map from new index to old.
     */
    public static Volume reordered(Volume v, int[] axes, boolean[] reversed) {
        Mat4 affine = v.affine().orElseThrow(() -> new IllegalArgumentException("no affine to update: " + v));
        int[] oldSize = {v.nx(), v.ny(), v.nz()}, size = new int[3];
        double[] newToOld = new double[16];
        newToOld[15] = 1;
        for (int a = 0; a < 3; a++) {
            size[a] = oldSize[axes[a]];
            newToOld[4 * axes[a] + a] = reversed[a] ? -1 : 1;
            newToOld[4 * axes[a] + 3] = reversed[a] ? size[a] - 1 : 0;
        }
        Volume stored = SyntheticVolumes.generate(size[0], size[1], size[2], (i, j, k) -> {
            int[] q = {i, j, k}, p = new int[3];
            for (int a = 0; a < 3; a++) p[axes[a]] = reversed[a] ? size[a] - 1 - q[a] : q[a];
            return (float) v.stored(v.index(p[0], p[1], p[2]));
        });
        return stored.withAffine(affine.times(Mat4.ofRows(newToOld)));
    }
}
