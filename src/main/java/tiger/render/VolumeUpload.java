package tiger.render;

import com.jogamp.opengl.GL3ES3;
import tiger.core.Texture3D;
import tiger.volume.Volume;
import tiger.volume.brick.BrickLayout;

/**
 * Puts a volume on the GPU the way it fits: one {@link VolumeTexture} when every axis is within {@code
 * GL_MAX_3D_TEXTURE_SIZE} and the texture within the GPU budget, else a {@link BrickedVolume} of the finest level
 * whose bricks fit. GL calls on the GL thread.
 */
public final class VolumeUpload {
    private VolumeUpload() {}

    /**
     * {@return whether {@code volume} goes as one texture: each axis at most {@code maxSize} and its texels (in the
     * format the texture would take) at most {@code budget} bytes}
     * @param volume the volume
     * @param eightBitAsR8 whether 8-bit data would be stored as R8
     * @param maxSize {@code GL_MAX_3D_TEXTURE_SIZE}
     * @param budget the GPU memory the volume may take
     */
    public static boolean fitsOneTexture(Volume volume, boolean eightBitAsR8, int maxSize, long budget) {
        boolean axes = volume.nx() <= maxSize && volume.ny() <= maxSize && volume.nz() <= maxSize;
        long bytes = volume.voxelCount()
                * new VolumeTexture(volume, eightBitAsR8).format().bytesPerTexel();
        return axes && bytes <= budget;
    }

    /**
     * Uploads {@code volume} as one texture or as bricks ({@link #fitsOneTexture}); frees what it made if that fails.
     * @param gl the context's GL, current on this thread
     * @param volume the volume
     * @param eightBitAsR8 whether 8-bit data goes as R8 in one texture
     * @param budget the GPU memory the volume may take, in bytes
     * @return the uploaded volume
     * @throws IllegalArgumentException when not even the coarsest level of bricks fits {@code budget}
     */
    public static SampledVolume upload(GL3ES3 gl, Volume volume, boolean eightBitAsR8, long budget) {
        if (fitsOneTexture(volume, eightBitAsR8, Texture3D.maxSize(gl), budget)) {
            VolumeTexture texture = new VolumeTexture(volume, eightBitAsR8);
            try {
                texture.upload(gl);
                return texture;
            } catch (RuntimeException e) {
                texture.dispose(gl);
                throw e;
            }
        }
        BrickedVolume bricks = new BrickedVolume(volume, BrickLayout.DEFAULT_PAYLOAD, budget);
        try {
            bricks.upload(gl);
            return bricks;
        } catch (RuntimeException e) {
            bricks.dispose(gl);
            throw e;
        }
    }
}
