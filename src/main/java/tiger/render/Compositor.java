package tiger.render;

/**
 * One scheme's compositing of one ray (docs/rendering.md section 5), the CPU side of the shader's
 * {@code raycast/compositing/<scheme>.glsl}: {@link RayIntegrator} walks the ray's samples once, in the order
 * {@link #walksBackwards} asks for, hands each to {@link #add} until {@link #done}, and takes the pixel from
 * {@link #finish}. A compositor holds one ray's state; {@link CompositingMode} makes a new one per ray.
 */
interface Compositor {
    /** Whether the walk runs from the exit point towards the eye; else from the eye outwards. */
    default boolean walksBackwards() {
        return false;
    }

    /** Takes sample {@code k} of {@code samples} into the composite. */
    void add(RayIntegrator.Samples samples, int k);

    /** Whether no later sample can change the pixel (the scheme's early exit). */
    default boolean done() {
        return false;
    }

    /** The composite after {@code taken} samples of {@code samples} (all of them unless {@link #done} stopped the walk). */
    RayIntegrator.Composite finish(RayIntegrator.Samples samples, int taken);
}
