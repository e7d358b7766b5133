package tiger.render;

import com.jogamp.opengl.GL3ES3;
import java.util.Optional;
import tiger.core.GLResource;
import tiger.core.Pass;
import tiger.core.Uniforms;
import tiger.math.Mat4;
import tiger.volume.ValueRange;

/**
 * A volume on the GPU as the ray caster samples it: one 3D texture ({@link VolumeTexture}), or bricks in an atlas
 * behind a page table ({@link BrickedVolume}, the shader's {@code BRICKED} variant). Either way a sample is the
 * contract's trilinear read of the volume, normalized by {@link #valueMapping}. GL calls on the GL thread.
 */
public interface SampledVolume extends GLResource {
    /** {@return the full-resolution grid's voxels along x, y and z} */
    int[] dimensions();

    /** {@return the box the volume fills, placed by its affine where it has one} */
    VolumeBox box();

    /** {@return the range of the volume's physical values the contract normalizes by unless a frame gives one} */
    ValueRange valueRange();

    /**
     * {@return a range that holds every physical value of the volume, for a projection's early exit; empty while one
     * is not known (out of core, until every brick of level 0 was read)}
     */
    Optional<ValueRange> valueBounds();

    /**
     * {@return the value range of every block, over every voxel a sample inside it can read; the same instance until
     * what is known of the ranges changes, so a caller may key what it derives by it}
     * @param margin voxels read beyond each block's edge ({@link BlockGrid#VALUE_MARGIN}, {@link
     *     BlockGrid#GRADIENT_MARGIN}, plus {@link #readReach})
     */
    BlockGrid blocks(int margin);

    /**
     * {@return the largest gradient magnitude over voxel centres, which normalizes a 2D TF's gradient axis}
     * @param range the normalization range
     */
    double maxGradient(ValueRange range);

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
     * Readies the volume for a frame of {@code s} before its uniforms are set: for streamed bricks, the uploads the
     * view needs; nothing for one texture.
     * @param gl the context's GL, current on this thread
     * @param s the frame's settings
     * @param model the box's model matrix
     */
    void prepareFrame(GL3ES3 gl, RenderSettings s, Mat4 model);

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
