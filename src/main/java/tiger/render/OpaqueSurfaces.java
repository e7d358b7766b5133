package tiger.render;

import tiger.math.Ray;
import tiger.math.Rgb;

/**
 * Opaque geometry for the CPU reference (docs/rendering.md section 8), answered per ray: where the ray first meets
 * a surface and that surface's colour there. The reference ends the ray's segment at the hit and composites over the
 * colour; {@link OpaqueGeometry} is the same geometry rasterized for the GPU renderer. Implementations must be safe
 * to call from several threads at once.
 */
@FunctionalInterface
public interface OpaqueSurfaces {
    /** No geometry: every ray runs through. */
    OpaqueSurfaces NONE = ray -> null;

    /**
     * A ray's first surface.
     * @param t the ray parameter of the hit, in world units from the ray's origin along its unit direction
     * @param colour the surface's colour there, which becomes the pixel's background
     */
    record Hit(double t, Rgb colour) {}

    /**
     * {@return the nearest surface the ray meets at {@code t ≥ 0}, or null if it meets none}
     * @param ray a camera ray in world coordinates, {@link tiger.math.Camera#ray}
     */
    Hit hit(Ray ray);
}
