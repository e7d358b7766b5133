package tiger.render;

import java.util.Optional;
import tiger.math.Mat4;
import tiger.math.Vec3;

/** The anatomical plane a slice of an oriented volume lies in, when it lies near one. */
public enum SlicePlane {
    /** Across the body's long axis: its normal runs superior–inferior. */
    AXIAL,
    /** Facing the patient: its normal runs anterior–posterior. */
    CORONAL,
    /** Between left and right: its normal runs left–right. */
    SAGITTAL;

    /** How far, in degrees, a slice's normal may turn from a patient axis and the slice still take its plane's name. */
    public static final double NEAR_ANGLE = 30;

    private static final double NEAR_COSINE = Math.cos(Math.toRadians(NEAR_ANGLE));

    /** {@return the plane's name in lower case, as a viewer labels a slice: "axial", "coronal" or "sagittal"} */
    public String label() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }

    /**
     * The plane of a slice across {@code axis}: the one whose normal lies within {@link #NEAR_ANGLE} of the slice's
     * normal (the cross product of its two in-plane voxel axes, so sheared affines are judged by the plane itself).
     * @param affine the volume's voxel index to RAS+ millimetres
     * @param axis the axis the slice is taken across
     * @return the plane, or empty for an oblique slice
     */
    public static Optional<SlicePlane> of(Mat4 affine, SliceAxis axis) {
        int a = axis == SliceAxis.X ? 1 : 0, b = axis == SliceAxis.Z ? 1 : 2;
        Vec3 normal = OrientationLabels.axisOf(affine, a).cross(OrientationLabels.axisOf(affine, b));
        double length = normal.length();
        if (!(length > 0)) return Optional.empty(); // a degenerate affine: no plane to name
        for (SlicePlane p : values()) {
            if (Math.abs(normal.get(p.patientAxis())) >= NEAR_COSINE * length) return Optional.of(p);
        }
        return Optional.empty();
    }

    /** The RAS+ axis the plane's normal runs along. */
    private int patientAxis() {
        return switch (this) {
            case AXIAL -> 2;
            case CORONAL -> 1;
            case SAGITTAL -> 0;
        };
    }
}
