package tiger.render;

import tiger.math.Mat4;
import tiger.math.Vec3;

/**
 * The resolution levels a frame's samples take by the footprint rule ({@link LevelOfDetail}), from the box's point
 * nearest the eye (the finest) to its farthest corner (the coarsest): the levels a streamed view shows once every
 * brick it needs is resident. Where bricks are still missing, samples fall back to coarser levels than these.
 * GL-free.
 *
 * @param finest the level of the nearest samples, 0 the full grid
 * @param coarsest the level of the farthest samples
 */
public record FootprintLevels(int finest, int coarsest) {
    /**
     * {@return the levels of {@code s}'s samples in {@code bricks} moved by {@code model}, at level-of-detail {@code
     * bias} (as given to {@link BrickedVolume#stream})}
     * @param bricks the bricked volume
     * @param s the frame's settings (its camera and height)
     * @param model the box's model matrix
     * @param bias the level-of-detail bias
     */
    public static FootprintLevels of(BrickedVolume bricks, RenderSettings s, Mat4 model, double bias) {
        VolumeBox box = bricks.box();
        Vec3 eye = box.vectorToBox(model.inverse().transformPoint(s.camera().eye()));
        Vec3 half = box.halfSize();
        double near = 0, far = 0;
        for (int a = 0; a < 3; a++) {
            double e = eye.get(a), h = half.get(a), gap = Math.max(0, Math.abs(e) - h), reach = Math.abs(e) + h;
            near += gap * gap;
            far += reach * reach;
        }
        LevelOfDetail lod = LevelOfDetail.of(s.camera(), s.height(), bias);
        int coarsest = bricks.layout().levelCount() - 1;
        double delta = box.referenceStep();
        return new FootprintLevels(
                lod.level(Math.sqrt(near), delta, coarsest), lod.level(Math.sqrt(far), delta, coarsest));
    }
}
