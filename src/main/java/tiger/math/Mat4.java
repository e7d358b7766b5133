package tiger.math;

/**
 * An immutable 4×4 matrix in double precision, stored column-major as OpenGL expects. The builders follow the
 * OpenGL conventions the shaders assume: right-handed world, eye space looking down −z, clip space with
 * {@code w = −z_eye} for a perspective.
 */
public final class Mat4 {
    private final double[] m;

    private Mat4(double[] columnMajor) {
        this.m = columnMajor;
    }

    /** {@return the identity matrix} */
    public static Mat4 identity() {
        double[] m = new double[16];
        m[0] = m[5] = m[10] = m[15] = 1;
        return new Mat4(m);
    }

    /**
     * {@return the matrix of these 16 elements, given row by row}
     * @param rowMajor the elements, row 0 first
     */
    public static Mat4 ofRows(double... rowMajor) {
        if (rowMajor.length != 16)
            throw new IllegalArgumentException("a 4x4 matrix takes 16 values, got " + rowMajor.length);
        double[] m = new double[16];
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) m[c * 4 + r] = rowMajor[r * 4 + c];
        }
        return new Mat4(m);
    }

    /**
     * Element at {@code row}, {@code col} (0-based).
     * @param row 0 to 3
     * @param col 0 to 3
     * @return the element
     */
    public double get(int row, int col) {
        return m[col * 4 + row];
    }

    /**
     * {@return a translation by {@code t}}
     * @param t the offset
     */
    public static Mat4 translation(Vec3 t) {
        Mat4 m = identity();
        m.m[12] = t.x();
        m.m[13] = t.y();
        m.m[14] = t.z();
        return m;
    }

    /**
     * The view matrix of an eye at {@code eye} looking at {@code target}, with {@code up} the image's upward
     * direction (it must not be parallel to the view direction; it need not be orthogonal to it).
     * @param eye the eye position
     * @param target the point looked at
     * @param up the image's upward direction
     * @return the view matrix
     */
    public static Mat4 lookAt(Vec3 eye, Vec3 target, Vec3 up) {
        Vec3 f = target.minus(eye).normalized();
        Vec3 r = f.cross(up).normalized();
        Vec3 u = r.cross(f);
        double[] m = {
            r.x(),
            u.x(),
            -f.x(),
            0,
            r.y(),
            u.y(),
            -f.y(),
            0,
            r.z(),
            u.z(),
            -f.z(),
            0,
            -r.dot(eye),
            -u.dot(eye),
            f.dot(eye),
            1,
        };
        return new Mat4(m);
    }

    /**
     * A perspective projection as gluPerspective: vertical field of view in degrees, aspect = width/height.
     * @param fovYDegrees vertical field of view in degrees
     * @param aspect width/height
     * @param near the near plane's distance, positive
     * @param far the far plane's distance, beyond near
     * @return the projection matrix
     */
    public static Mat4 perspective(double fovYDegrees, double aspect, double near, double far) {
        requireDepthRange(near, far);
        if (!(near > 0)) throw new IllegalArgumentException("perspective near plane must be > 0, got " + near);
        double f = 1 / Math.tan(Math.toRadians(fovYDegrees) / 2);
        double[] m = new double[16];
        m[0] = f / aspect;
        m[5] = f;
        m[10] = (far + near) / (near - far);
        m[11] = -1;
        m[14] = 2 * far * near / (near - far);
        return new Mat4(m);
    }

    /**
     * A symmetric orthographic projection as glOrtho(−w/2, w/2, −h/2, h/2, near, far).
     * @param width the view width w
     * @param height the view height h
     * @param near the near plane's distance
     * @param far the far plane's distance
     * @return the projection matrix
     */
    public static Mat4 orthographic(double width, double height, double near, double far) {
        requireDepthRange(near, far);
        double[] m = new double[16];
        m[0] = 2 / width;
        m[5] = 2 / height;
        m[10] = -2 / (far - near);
        m[14] = -(far + near) / (far - near);
        m[15] = 1;
        return new Mat4(m);
    }

    private static void requireDepthRange(double near, double far) {
        if (!(far > near)) throw new IllegalArgumentException("far (" + far + ") must exceed near (" + near + ")");
    }

    /**
     * {@code this · other}: applies {@code other} first.
     * @param other the matrix applied first
     * @return the product
     */
    public Mat4 times(Mat4 other) {
        double[] r = new double[16];
        for (int col = 0; col < 4; col++) {
            for (int row = 0; row < 4; row++) {
                double s = 0;
                for (int k = 0; k < 4; k++) s += get(row, k) * other.get(k, col);
                r[col * 4 + row] = s;
            }
        }
        return new Mat4(r);
    }

    /**
     * The inverse, by Gauss–Jordan elimination with partial pivoting.
     * @return the inverse matrix
     */
    public Mat4 inverse() {
        double[][] a = new double[4][8];
        for (int row = 0; row < 4; row++) {
            for (int col = 0; col < 4; col++) a[row][col] = get(row, col);
            a[row][4 + row] = 1;
        }
        for (int col = 0; col < 4; col++) {
            int pivot = col;
            for (int row = col + 1; row < 4; row++) {
                if (Math.abs(a[row][col]) > Math.abs(a[pivot][col])) pivot = row;
            }
            if (a[pivot][col] == 0) throw new ArithmeticException("matrix is singular");
            double[] swap = a[col];
            a[col] = a[pivot];
            a[pivot] = swap;
            double inv = 1 / a[col][col];
            for (int k = 0; k < 8; k++) a[col][k] *= inv;
            for (int row = 0; row < 4; row++) {
                if (row == col) continue;
                double factor = a[row][col];
                for (int k = 0; k < 8; k++) a[row][k] -= factor * a[col][k];
            }
        }
        double[] r = new double[16];
        for (int row = 0; row < 4; row++) {
            for (int col = 0; col < 4; col++) r[col * 4 + row] = a[row][4 + col];
        }
        return new Mat4(r);
    }

    /**
     * Transforms the point {@code (p, 1)} and divides by the resulting w.
     * @param p the point
     * @return the transformed point
     */
    public Vec3 transformPoint(Vec3 p) {
        double[] c = new double[4];
        for (int row = 0; row < 4; row++) {
            c[row] = get(row, 0) * p.x() + get(row, 1) * p.y() + get(row, 2) * p.z() + get(row, 3);
        }
        return new Vec3(c[0] / c[3], c[1] / c[3], c[2] / c[3]);
    }

    /**
     * The 16 elements column-major in single precision, as {@code glUniformMatrix4fv(..., false, ...)} takes them.
     * @return 16 floats
     */
    public float[] toFloatArray() {
        float[] f = new float[16];
        for (int i = 0; i < 16; i++) f[i] = (float) m[i];
        return f;
    }
}
