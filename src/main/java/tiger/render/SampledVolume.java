package tiger.render;

import tiger.core.GLResource;
import tiger.core.Pass;
import tiger.core.Uniforms;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * A volume on the GPU as the ray caster samples it: one 3D texture ({@link VolumeTexture}), or bricks in an atlas
 * behind a page table ({@link BrickedVolume}, the shader's {@code BRICKED} variant). Either way a sample is the
 * contract's trilinear read of the volume, normalized by {@link #valueMapping}. GL calls on the GL thread.
 */
public interface SampledVolume extends GLResource {
    /** {@return the volume at full resolution, for the box, the occupancy and the gradients' maximum} */
    Volume volume();

    /**
     * {@return the (scale, offset) that take a texture read to the normalized value for {@code range}}
     * @param range the normalization range
     */
    float[] valueMapping(ValueRange range);

    /** {@return whether the shader samples bricks through a page table ({@code BRICKED}) rather than one texture} */
    boolean bricked();

    /** {@return the resolution level the shader samples: 0, the full grid, for one texture} */
    int level();

    /**
     * Makes the volume's textures inputs of a ray-casting pass.
     * @param pass the pass
     */
    void bindTo(Pass pass);

    /**
     * Sets what the sampling code reads besides the textures; before each frame.
     * @param u the pass's uniforms
     */
    void setUniforms(Uniforms u);

    /**
     * {@return how many voxels of the full-resolution grid beyond a trilinear read's own a sample may read: 0 for
     * the full-resolution grid, more where coarser levels are sampled, so that occupancy stays conservative}
     */
    int readReach();

    /** {@return the bytes of texture memory held} */
    long byteSize();
}
