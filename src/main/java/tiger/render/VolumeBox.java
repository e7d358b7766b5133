package tiger.render;

import java.util.Optional;
import tiger.math.Ray;
import tiger.math.Vec3;
import tiger.volume.Volume;

/**
 * A volume's box in world space (docs/rendering.md sections 1 and 4): centred at the origin with half-size
 * {@code h = e/(2·max e)} for the physical extent {@code e}, so that its largest side is 1, and the reference
 * step {@code δ}, the world length of one voxel along the finest axis. GL-free, so that the GPU renderer builds
 * its box geometry and step uniforms from the same numbers as the CPU reference.
 *
 * @param halfSize      {@code h}
 * @param referenceStep {@code δ = min_i(2·h_i/n_i)}
 */
public record VolumeBox(Vec3 halfSize, double referenceStep) {

    /** The part {@code [tIn, tOut]} of a ray inside the box, with {@code 0 ≤ tIn < tOut}. */
    public record Segment(double tIn, double tOut) {
        /** {@return {@code tOut − tIn}, the segment's length in world units along a unit-direction ray} */
        public double length() {
            return tOut - tIn;
        }
    }

    /**
     * {@return the box of {@code volume}'s grid and voxel spacing}
     * @param volume the volume
     */
    public static VolumeBox of(Volume volume) {
        return of(volume.nx(), volume.ny(), volume.nz(), volume.sx(), volume.sy(), volume.sz());
    }

    /**
     * {@return the box of an {@code nx×ny×nz} grid with voxel spacing {@code (sx, sy, sz)}}
     * @param nx voxels along x
     * @param ny voxels along y
     * @param nz voxels along z
     * @param sx voxel spacing along x, in physical units
     * @param sy voxel spacing along y
     * @param sz voxel spacing along z
     */
    public static VolumeBox of(int nx, int ny, int nz, double sx, double sy, double sz) {
        double ex = nx * sx, ey = ny * sy, ez = nz * sz;
        double scale = 2 * Math.max(ex, Math.max(ey, ez));
        Vec3 h = new Vec3(ex / scale, ey / scale, ez / scale);
        double delta = Math.min(2 * h.x() / nx, Math.min(2 * h.y() / ny, 2 * h.z() / nz));
        return new VolumeBox(h, delta);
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
     * parallel to it.
     * @param ray the ray in world coordinates
     * @param clipping the crop box and clip planes
     * @return its segment inside all of them, or empty
     */
    public Optional<Segment> clip(Ray ray, Clipping clipping) {
        double tIn = 0, tOut = Double.POSITIVE_INFINITY;
        for (int axis = 0; axis < 3; axis++) {
            double o = ray.origin().get(axis), d = ray.direction().get(axis), h = halfSize.get(axis);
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
     * {@return the texture coordinate {@code p = x/(2h) + ½} of a world point {@code x}}
     * @param world {@code x}
     */
    public Vec3 toTexture(Vec3 world) {
        return new Vec3(
                world.x() / (2 * halfSize.x()) + 0.5,
                world.y() / (2 * halfSize.y()) + 0.5,
                world.z() / (2 * halfSize.z()) + 0.5);
    }
}
