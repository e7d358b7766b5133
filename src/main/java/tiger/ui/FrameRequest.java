package tiger.ui;

import tiger.math.Mat4;
import tiger.render.GeometryPainter;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.volume.GradientVolume;
import tiger.volume.Volume;

/**
 * A snapshot of what a {@link VolumeView} should show, posted from the EDT to its render thread: all of it
 * immutable, so the render thread reads no field the EDT may be changing. {@code settings} carry the view's size.
 *
 * @param volume the volume in memory, or of a streamed store the small one its panels show (identifying the store)
 * @param store the store streamed out of core instead of uploading {@code volume}, or null
 * @param geometry the host's opaque meshes, or null
 * @param geometryRevision counts the host's changes to its meshes, so that a request after one is a new request
 */
record FrameRequest(
        Volume volume,
        OutOfCoreStore store,
        GradientVolume gradients,
        Mat4 model,
        RenderSettings settings,
        GeometryPainter geometry,
        long geometryRevision) {
    /**
     * Whether this request follows {@code previous} as an interaction does: the same volume, gradients, meshes,
     * scheme and settings but for the camera, the model matrix, the transfer function (of the same kind), the step,
     * the value range, the cuts (crop box and clip planes, dragged by sliders) or the isosurfaces (dragged as
     * thumbs), the changes a progressive view answers with cheaper images first.
     */
    boolean isInteractionAfter(FrameRequest previous) {
        if (previous == null
                || volume != previous.volume
                || store != previous.store
                || gradients != previous.gradients
                || geometry != previous.geometry
                || geometryRevision != previous.geometryRevision) return false;
        RenderSettings p = previous.settings, s = settings;
        if (s.mode() != p.mode()
                || (s.transferFunction1D() == null) != (p.transferFunction1D() == null)
                || (s.transferFunction2D() == null) != (p.transferFunction2D() == null)) return false;
        RenderSettings.Builder b = s.toBuilder()
                .camera(p.camera())
                .step(p.step())
                .valueRange(p.valueRange())
                .clipping(p.clipping())
                .isoSurfaces(p.isoSurfaces());
        if (p.transferFunction1D() != null) b.transferFunction1D(p.transferFunction1D());
        if (p.transferFunction2D() != null) b.transferFunction2D(p.transferFunction2D());
        return b.build().equals(p);
    }
}
