package tiger.render;

import java.util.Optional;
import java.util.logging.Logger;
import tiger.math.Mat4;
import tiger.math.Ray;
import tiger.math.Vec3;
import tiger.volume.PatientDirection;
import tiger.volume.Volume;

/**
 * A volume's box in world space (docs/rendering.md sections 1, 4 and 7) and the reference step {@code δ}, the world
 * length of one voxel along the finest axis. GL-free, so that the GPU renderer builds its rays, step and footprint
 * from the same numbers as the CPU reference.
 * <p>
 * Positions are computed in the axis-aligned <em>box frame</em> {@code b ∈ [−h, h]}, with texture coordinate
 * {@code p = b/(2h) + ½}. Without an affine the box frame is the world, the box of section 1 with half-size
 * {@code h = e/(2·max e)} for the physical extent {@code e}. With one ({@link Volume#affine()}, section 7) the world
 * is the display frame and a linear map {@code x = G·b} takes the box frame to it: the box becomes the affine's
 * parallelepiped, centred and scaled by {@code 1/max_i(n_i·|m_i|)}, and {@code h} is section 1's box with spacing
 * {@code |m_i|}. A ray goes into the box frame with its parameter {@code t} kept in world units, so segment lengths,
 * steps and clip planes keep their world meaning.
 */
public final class VolumeBox {
    private static final Logger LOG = Logger.getLogger(VolumeBox.class.getName());
    private final Vec3 halfSize;
    private final Vec3 voxelSize;
    private final double referenceStep;
    private final Mat4 boxToWorld, worldToBox; // null without an affine: the box frame is the world

    /** The part {@code [tIn, tOut]} of a ray inside the box, with {@code 0 ≤ tIn < tOut}. */
    public record Segment(double tIn, double tOut) {
        /** {@return {@code tOut − tIn}, the segment's length in world units along a unit-direction ray} */
        public double length() {
            return tOut - tIn;
        }
    }

    private VolumeBox(Vec3 h, int nx, int ny, int nz, Mat4 boxToWorld) {
        this.halfSize = h;
        this.voxelSize = new Vec3(2 * h.x() / nx, 2 * h.y() / ny, 2 * h.z() / nz);
        this.referenceStep = Math.min(voxelSize.x(), Math.min(voxelSize.y(), voxelSize.z()));
        this.boxToWorld = boxToWorld;
        this.worldToBox = boxToWorld == null ? null : boxToWorld.inverse();
    }

    /**
     * The box of {@code volume}: placed by its affine where it has one, else of its grid and spacing. An affine that
     * places no grid (a zero column, or axes in one plane, as a header with a zero pixdim gives) is passed over with
     * a logged warning, and the volume is shown as section 1 says, as it was before affines were read.
     * @param volume the volume
     * @return its box
     */
    public static VolumeBox of(Volume volume) {
        Optional<Mat4> affine = volume.affine();
        if (affine.isPresent()) {
            try {
                return oriented(volume.nx(), volume.ny(), volume.nz(), affine.get());
            } catch (IllegalArgumentException e) {
                LOG.warning(volume + ": " + e.getMessage() + "; it is shown unplaced (docs/rendering.md section 1)");
            }
        }
        return of(volume.nx(), volume.ny(), volume.nz(), volume.sx(), volume.sy(), volume.sz());
    }

    /**
     * {@return the box of an {@code nx×ny×nz} grid with voxel spacing {@code (sx, sy, sz)}, the box frame the world}
     * @param nx voxels along x
     * @param ny voxels along y
     * @param nz voxels along z
     * @param sx voxel spacing along x, in physical units
     * @param sy voxel spacing along y
     * @param sz voxel spacing along z
     */
    public static VolumeBox of(int nx, int ny, int nz, double sx, double sy, double sz) {
        return new VolumeBox(halfSize(nx, ny, nz, sx, sy, sz), nx, ny, nz, null);
    }

    private static Vec3 halfSize(int nx, int ny, int nz, double sx, double sy, double sz) {
        double ex = nx * sx, ey = ny * sy, ez = nz * sz;
        double scale = 2 * Math.max(ex, Math.max(ey, ez));
        return new Vec3(ex / scale, ey / scale, ez / scale);
    }

    /**
     * The box of an {@code nx×ny×nz} grid placed by {@code affine} (voxel index to RAS+ millimetres) in the display
     * frame of docs/rendering.md section 7, {@code x_D = −x_RAS}, {@code y_D = z_RAS}, {@code z_D = y_RAS}: column
     * {@code i} of {@code G} is the display direction of the affine's column {@code m_i}, and the box frame's spacing
     * is {@code |m_i|}, so that {@code x = G·b} is the parallelepiped centred and scaled as the contract says and
     * {@code δ = min_i |m_i| · scale}. The affine's translation only moves the box, which is centred anyway.
     * @param nx voxels along i
     * @param ny voxels along j
     * @param nz voxels along k
     * @param affine voxel index to RAS+ millimetres
     * @return the box
     * @throws IllegalArgumentException when the affine's linear part is singular or not finite
     */
    public static VolumeBox oriented(int nx, int ny, int nz, Mat4 affine) {
        double[] length = new double[3];
        Vec3[] column = new Vec3[3];
        for (int i = 0; i < 3; i++) {
            Vec3 m = new Vec3(affine.get(0, i), affine.get(1, i), affine.get(2, i));
            length[i] = m.length();
            if (!(length[i] > 0) || !Double.isFinite(length[i])) {
                throw new IllegalArgumentException("the volume's affine has a zero or non-finite column " + i + " ("
                        + m.x() + ", " + m.y() + ", " + m.z() + "): it places no voxel grid");
            }
            column[i] = PatientDirection.displayOfRas(m).times(1 / length[i]);
        }
        // unit columns: |det| is 1 for orthogonal axes and falls to 0 as they fold into one plane
        if (!(Math.abs(column[0].dot(column[1].cross(column[2]))) > 1e-6)) {
            throw new IllegalArgumentException(
                    "the volume's affine is singular (its voxel axes lie in one plane): it places no voxel grid");
        }
        Mat4 boxToWorld = Mat4.ofRows(
                column[0].x(),
                column[1].x(),
                column[2].x(),
                0,
                column[0].y(),
                column[1].y(),
                column[2].y(),
                0,
                column[0].z(),
                column[1].z(),
                column[2].z(),
                0,
                0,
                0,
                0,
                1);
        Vec3 h = halfSize(nx, ny, nz, length[0], length[1], length[2]);
        return new VolumeBox(h, nx, ny, nz, boxToWorld);
    }

    /** {@return {@code h}, the box's half-size in the box frame} */
    public Vec3 halfSize() {
        return halfSize;
    }

    /** {@return {@code δ = min_i(2·h_i/n_i)}, in world units} */
    public double referenceStep() {
        return referenceStep;
    }

    /** {@return the size {@code 2h_i/n_i} of a voxel along each axis of the box frame} */
    public Vec3 voxelSize() {
        return voxelSize;
    }

    /** {@return whether the volume's affine places the box (a map {@code G} other than the identity)} */
    public boolean oriented() {
        return boxToWorld != null;
    }

    /** {@return {@code G}, the linear map from the box frame to the world (the identity without an affine)} */
    public Mat4 boxToWorld() {
        return boxToWorld == null ? Mat4.identity() : boxToWorld;
    }

    /**
     * {@return a world vector in the box frame, {@code G⁻¹·v}}
     * @param world {@code v}
     */
    public Vec3 vectorToBox(Vec3 world) {
        return worldToBox == null ? world : linear(worldToBox, world);
    }

    /**
     * {@return a box-frame point in the world, {@code G·b}}
     * @param box {@code b}
     */
    public Vec3 pointToWorld(Vec3 box) {
        return boxToWorld == null ? box : linear(boxToWorld, box);
    }

    /**
     * {@return the ray in the box frame, {@code G⁻¹·origin + t·G⁻¹·direction}: the same points at the same
     * {@code t}, so that {@code t} stays in world units (the direction is no longer of unit length there)}
     * @param world the ray in world coordinates
     */
    public Ray toBoxFrame(Ray world) {
        return worldToBox == null ? world : new Ray(vectorToBox(world.origin()), vectorToBox(world.direction()));
    }

    /**
     * {@return a world half-space {@code n·x ≤ e} in the box frame, {@code (Gᵀn)·b ≤ e}}
     * @param plane the half-space in world coordinates
     */
    public ClipPlane toBoxFrame(ClipPlane plane) {
        if (boxToWorld == null) return plane;
        Vec3 n = plane.normal();
        double[] c = new double[3];
        for (int col = 0; col < 3; col++) {
            c[col] = boxToWorld.get(0, col) * n.x() + boxToWorld.get(1, col) * n.y() + boxToWorld.get(2, col) * n.z();
        }
        return new ClipPlane(new Vec3(c[0], c[1], c[2]), plane.offset());
    }

    /**
     * The shading normal of docs/rendering.md section 5, {@code N = J^(−T)·g}, with {@code J = G·diag(w)} the map
     * from voxel index to world and {@code w} the {@link #voxelSize()}: {@code g_i/w_i} without an affine.
     * @param g the gradient in voxel-index units, {x, y, z}
     * @return {@code N} in world units (not normalized)
     */
    public Vec3 normal(double[] g) {
        return normalToWorld(new Vec3(g[0] / voxelSize.x(), g[1] / voxelSize.y(), g[2] / voxelSize.z()));
    }

    /**
     * {@return a normal of the box frame (a gradient per box-frame length) in the world, {@code G^(−T)·n}}
     * @param n the normal in the box frame
     */
    public Vec3 normalToWorld(Vec3 n) {
        if (worldToBox == null) return n;
        double[] c = new double[3];
        for (int row = 0; row < 3; row++) {
            c[row] = worldToBox.get(0, row) * n.x() + worldToBox.get(1, row) * n.y() + worldToBox.get(2, row) * n.z();
        }
        return new Vec3(c[0], c[1], c[2]);
    }

    /**
     * Clips a ray to the box by the slab method. A ray parallel to a face is tested against that slab directly
     * (no 0/0), and one that runs in the face's plane, or outside it by at most {@link #grazingLength()}, lies on the
     * face and is sampled (clamped to the edge voxels), so that the float rounding of a GPU ray's origin cannot
     * move it out of the box. A ray whose origin lies inside starts at its origin ({@code tIn = 0}), and a ray that
     * misses or only grazes the box (a segment no longer than {@link #grazingLength()}: across an edge or a corner)
     * gives nothing, so its pixel shows the background.
     * @param ray the ray in world coordinates
     * @return its segment inside the box, or empty
     */
    public Optional<Segment> clip(Ray ray) {
        return clip(ray, Clipping.NONE);
    }

    /**
     * Clips a ray to the box, the crop box and the clip half-spaces of docs/rendering.md section 8, as
     * {@link #clip(Ray)} does to the box alone: the crop box is a smaller box, and a half-space {@code n·x ≤ e}
     * bounds {@code t} from above or below where the ray crosses its plane, or keeps or drops the whole ray that runs
     * parallel to it. The slabs are those of the box frame ({@link #toBoxFrame(Ray)}), {@code t} is the world's.
     * @param ray the ray in world coordinates
     * @param clipping the crop box and clip planes
     * @return its segment inside all of them, or empty
     */
    public Optional<Segment> clip(Ray ray, Clipping clipping) {
        Ray local = toBoxFrame(ray);
        double tIn = 0, tOut = Double.POSITIVE_INFINITY;
        for (int axis = 0; axis < 3; axis++) {
            double o = local.origin().get(axis), d = local.direction().get(axis), h = halfSize.get(axis);
            double lo = (2 * clipping.cropMin().get(axis) - 1) * h,
                    hi = (2 * clipping.cropMax().get(axis) - 1) * h;
            if (d == 0) {
                if (o < lo - grazingLength() || o > hi + grazingLength()) return Optional.empty();
                continue;
            }
            double t1 = (lo - o) / d, t2 = (hi - o) / d;
            tIn = Math.max(tIn, Math.min(t1, t2));
            tOut = Math.min(tOut, Math.max(t1, t2));
        }
        for (ClipPlane plane : clipping.planes()) {
            double along = plane.normal().dot(ray.direction()),
                    room = plane.offset() - plane.normal().dot(ray.origin());
            if (along == 0) {
                if (room < 0) return Optional.empty();
            } else if (along > 0) {
                tOut = Math.min(tOut, room / along);
            } else {
                tIn = Math.max(tIn, room / along);
            }
        }
        return tOut - tIn > grazingLength() ? Optional.of(new Segment(tIn, tOut)) : Optional.empty();
    }

    /**
     * Rays that touch the box only within this distance graze it and show the background (see {@link #clip}): a
     * thousandth of {@code δ}, far below anything a sample could see, and far above float32 rounding of the entry and
     * exit points and of a ray's origin, so that the GPU and the reference agree about which pixels the box covers.
     * @return the distance in world units
     */
    public double grazingLength() {
        return 1e-3 * referenceStep;
    }

    /**
     * {@return the texture coordinate {@code p = b/(2h) + ½} of a world point {@code x = G·b}}
     * @param world {@code x}
     */
    public Vec3 toTexture(Vec3 world) {
        Vec3 b = vectorToBox(world);
        return new Vec3(
                b.x() / (2 * halfSize.x()) + 0.5, b.y() / (2 * halfSize.y()) + 0.5, b.z() / (2 * halfSize.z()) + 0.5);
    }

    private static Vec3 linear(Mat4 m, Vec3 v) {
        return new Vec3(
                m.get(0, 0) * v.x() + m.get(0, 1) * v.y() + m.get(0, 2) * v.z(),
                m.get(1, 0) * v.x() + m.get(1, 1) * v.y() + m.get(1, 2) * v.z(),
                m.get(2, 0) * v.x() + m.get(2, 1) * v.y() + m.get(2, 2) * v.z());
    }
}
