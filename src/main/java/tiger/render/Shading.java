package tiger.render;

import tiger.math.Vec3;

/**
 * Optional Blinn–Phong shading of composited samples with a headlight, an extension of docs/rendering.md section 5
 * that both renderers implement the same way. At a sample with TF colour {@code c}, the normal is the contract's
 * gradient (section 2) taken to world units, {@code N = J^(−T)·g} with {@code J} the map from voxel index to world
 * (for an unrotated box {@code N = (g_x/w_x, g_y/w_y, g_z/w_z)}, {@code w} the world size of a voxel along each
 * axis); the light and the viewer sit at the eye, so with {@code L} the unit
 * vector from the sample towards the eye, {@code H = L}. Two-sided: {@code d = |N·L|}. The shaded colour is
 * {@code clamp(c·(ambient + diffuse·d) + specular·d^shininess, 0, 1)}; opacity is unchanged, and a sample whose
 * gradient is zero keeps {@code c}.
 */
public record Shading(double ambient, double diffuse, double specular, double shininess) {
    /** A soft material: generous ambient, so dim faces stay readable, and a small highlight. */
    public static final Shading DEFAULT = new Shading(0.4, 0.7, 0.3, 24);

    /**
     * Checks the coefficients.
     * @param ambient the ambient coefficient, at least 0
     * @param diffuse the diffuse coefficient, at least 0
     * @param specular the specular coefficient, at least 0
     * @param shininess the specular exponent, at least 1
     * @throws IllegalArgumentException when one is out of range or not finite
     */
    public Shading {
        if (!(ambient >= 0 && diffuse >= 0 && specular >= 0 && shininess >= 1)
                || !Double.isFinite(ambient + diffuse + specular + shininess)) {
            throw new IllegalArgumentException(
                    "shading needs finite non-negative coefficients and shininess >= 1, got " + this);
        }
    }

    /** The shaded channel for TF channel {@code c} and {@code d = |N·L|}. */
    double shade(double c, double d) {
        double s = c * (ambient + diffuse * d) + specular * Math.pow(d, shininess);
        return s < 0 ? 0 : (s > 1 ? 1 : s);
    }

    /** {@code |N·L|/|N|} for the world normal {@code N} ({@link VolumeBox#normal}) and towards-eye {@code l}; -1 if N = 0. */
    static double facing(Vec3 n, Vec3 l) {
        double nx = n.x(), ny = n.y(), nz = n.z();
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (len == 0) return -1;
        return Math.abs((nx * l.x() + ny * l.y() + nz * l.z()) / len);
    }
}
