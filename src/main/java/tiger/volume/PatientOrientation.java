package tiger.volume;

import tiger.math.Mat4;

/**
 * The orientation code of an index-to-RAS+ affine, as nibabel's {@code aff2axcodes} spells it: for each voxel axis
 * i, j, k the patient direction it runs towards (R or L, A or P, S or I), e.g. {@code RAS} or {@code LPI}; or
 * {@code oblique} when an axis is not along one patient axis to within {@link #TOLERANCE} of its direction cosines.
 */
public final class PatientOrientation {
    /** How far an axis' largest direction cosine may fall short of 1 and still count as along that patient axis. */
    static final double TOLERANCE = 1e-4;

    private PatientOrientation() {}

    /**
     * {@return the orientation code of {@code affine}: three letters, or {@code oblique}}
     * @param affine voxel index to RAS+ millimetres
     */
    public static String code(Mat4 affine) {
        StringBuilder code = new StringBuilder();
        for (int axis = 0; axis < 3; axis++) {
            double length = Math.sqrt(sq(affine.get(0, axis)) + sq(affine.get(1, axis)) + sq(affine.get(2, axis)));
            int along = 0;
            for (int r = 1; r < 3; r++)
                if (Math.abs(affine.get(r, axis)) > Math.abs(affine.get(along, axis))) along = r;
            double cosine = affine.get(along, axis) / length;
            if (!(Math.abs(cosine) >= 1 - TOLERANCE)) return "oblique";
            code.append(PatientDirection.letter(along, cosine > 0));
        }
        return code.toString();
    }

    private static double sq(double x) {
        return x * x;
    }
}
