package tiger.render;

import java.util.List;
import java.util.Objects;
import tiger.math.Camera;
import tiger.math.Rgb;
import tiger.tf.TransferFunctionImage;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * Everything that fixes a rendered image besides the volume, shared by the GPU renderer and the CPU reference so
 * that both render the same thing (docs/rendering.md sections 2–5). Immutable; make one with {@link #builder}.
 *
 * @param mode              compositing scheme
 * @param step              sampling step {@code s} in voxels ({@code Δ = s·δ}), default 0.5
 * @param ertThreshold      front-to-back stops once the accumulated opacity reaches it; in (0, 1], default 0.99,
 *                          and 1 disables early termination
 * @param jitter            whether each pixel offsets its samples by {@link JitterHash#offset} instead of ½
 * @param seed              the jitter hash's seed
 * @param background        colour {@code B} under the composite, channels in [0, 1], default black
 * @param width             image width in pixels
 * @param height            image height in pixels
 * @param camera            the orbit camera
 * @param valueRange        {@code (lo, hi)} of normalization, or null for the volume's own range
 * @param transferFunction1D value → RGBA, or null
 * @param transferFunction2D (value, normalized gradient magnitude) → RGBA, or null; at most one TF is set.
 *                          Front-to-back and back-to-front need one; the projections take no TF (grey) or a 1D one,
 *                          since the contract defines no gradient for a projected value
 * @param gradientSource    where the GPU takes a 2D TF's gradient from; the CPU reference always uses the definition
 * @param skipEmptySpace    whether the GPU composite leaps over blocks the TF makes fully transparent (exact: such
 *                          samples add nothing), default on; the reference ignores it
 * @param projectionEarlyExit whether MIP (MinIP) rays stop once they reach the largest (smallest) value the data
 *                          can take (exact), default on; the reference ignores it
 * @param shading           Blinn–Phong shading of the composite's samples ({@link Shading}), or null for none (the
 *                          default, and the contract's picture)
 * @param clipping          the crop box and clip planes of docs/rendering.md section 8, default {@link Clipping#NONE}
 * @param isoSurfaces       the surfaces of {@link CompositingMode#ISO}, one to {@link IsoSurface#MAX_SURFACES} of them
 *                          there (it takes no TF); other schemes ignore them
 * @param classification    how the composite turns the volume into colour and opacity, default
 *                          {@link Classification#MIDPOINT}; {@link Classification#PREINTEGRATED} needs front-to-back
 *                          or back-to-front with a 1D TF, no shading and no jitter
 */
public record RenderSettings(
        CompositingMode mode,
        double step,
        double ertThreshold,
        boolean jitter,
        int seed,
        Rgb background,
        int width,
        int height,
        Camera camera,
        ValueRange valueRange,
        TransferFunctionImage transferFunction1D,
        TransferFunctionImage transferFunction2D,
        GradientSource gradientSource,
        boolean skipEmptySpace,
        boolean projectionEarlyExit,
        Shading shading,
        Clipping clipping,
        List<IsoSurface> isoSurfaces,
        Classification classification) {
    /** The default sampling step {@code s}, in voxels. */
    public static final double DEFAULT_STEP = 0.5;
    /** The default early-termination threshold. */
    public static final double DEFAULT_ERT_THRESHOLD = 0.99;

    /**
     * Checks the settings against each other and copies the isosurfaces.
     * @param mode compositing scheme
     * @param step sampling step {@code s} in voxels, positive and finite
     * @param ertThreshold early-termination threshold in (0, 1]
     * @param jitter whether samples are jittered
     * @param seed the jitter hash's seed
     * @param background colour {@code B}, channels in [0, 1]
     * @param width image width in pixels, positive
     * @param height image height in pixels, positive
     * @param camera the orbit camera
     * @param valueRange the normalization range, or null for the volume's own
     * @param transferFunction1D value → RGBA, or null
     * @param transferFunction2D (value, normalized gradient magnitude) → RGBA, or null
     * @param gradientSource where the GPU takes a 2D TF's gradient from
     * @param skipEmptySpace whether the GPU leaps over empty blocks
     * @param projectionEarlyExit whether MIP (MinIP) rays stop at the data's largest (smallest) value
     * @param shading the shading, or null for none
     * @param clipping the crop box and clip planes
     * @param isoSurfaces the surfaces of {@link CompositingMode#ISO}
     * @param classification the composite's classification
     * @throws NullPointerException when the mode, background, camera, gradient source, clipping or classification is
     *         null
     * @throws IllegalArgumentException when a number lies outside its range, both TFs are set, a composite scheme
     *         has no TF, a projection has a 2D TF, iso has no (or too many) surfaces, or pre-integration is asked
     *         for where it is not defined
     */
    public RenderSettings {
        Objects.requireNonNull(mode, "mode");
        Objects.requireNonNull(background, "background");
        Objects.requireNonNull(camera, "camera");
        Objects.requireNonNull(gradientSource, "gradientSource");
        Objects.requireNonNull(clipping, "clipping");
        Objects.requireNonNull(classification, "classification");
        isoSurfaces = List.copyOf(isoSurfaces);
        if (!(step > 0) || Double.isInfinite(step)) {
            throw new IllegalArgumentException("step must be positive and finite, got " + step);
        }
        if (!(ertThreshold > 0 && ertThreshold <= 1)) {
            throw new IllegalArgumentException("early termination threshold must lie in (0, 1], got " + ertThreshold);
        }
        if (!inUnitInterval(background.r()) || !inUnitInterval(background.g()) || !inUnitInterval(background.b())) {
            throw new IllegalArgumentException("background channels must lie in [0, 1], got " + background);
        }
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("image size must be positive, got " + width + "x" + height);
        }
        if (transferFunction1D != null && transferFunction2D != null) {
            throw new IllegalArgumentException("give a 1D or a 2D transfer function, not both");
        }
        if (isoSurfaces.size() > IsoSurface.MAX_SURFACES || mode == CompositingMode.ISO && isoSurfaces.isEmpty()) {
            throw new IllegalArgumentException("iso shows 1 to " + IsoSurface.MAX_SURFACES
                    + " isosurfaces (--iso VALUE R G B A), got " + isoSurfaces.size());
        }
        if (!mode.isProjection()
                && mode != CompositingMode.ISO
                && transferFunction1D == null
                && transferFunction2D == null) {
            throw new IllegalArgumentException(mode.cliName() + " needs a 1D or 2D transfer function");
        }
        if (mode.isProjection() && transferFunction2D != null) {
            throw new IllegalArgumentException(mode.cliName() + " takes no 2D transfer function (none or a 1D one)");
        }
        if (classification == Classification.PREINTEGRATED) {
            // the table integrates a 1D TF over a linear value: a gradient, a jittered end or a projection has none
            if (mode != CompositingMode.FRONT_TO_BACK && mode != CompositingMode.BACK_TO_FRONT) {
                throw new IllegalArgumentException(
                        "--classification preintegrated applies to --mode ftb and btf, not " + mode.cliName());
            }
            if (transferFunction1D == null || shading != null || jitter) {
                throw new IllegalArgumentException("--classification preintegrated needs a 1D transfer function"
                        + " (--tf), no --tf2d, --shade or --jitter");
            }
        }
    }

    private static boolean inUnitInterval(double c) {
        return c >= 0 && c <= 1;
    }

    /**
     * {@return settings for a {@code width}×{@code height} image with the contract's defaults; set a TF before ftb or
     * btf}
     * @param width image width in pixels
     * @param height image height in pixels
     */
    public static Builder builder(int width, int height) {
        return new Builder(width, height);
    }

    /** {@return a builder that starts from these settings} */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /**
     * {@return the normalization range for {@code volume}: {@link #valueRange()} or, when that is null, the volume's
     * own}
     * @param volume the volume rendered
     */
    public ValueRange rangeFor(Volume volume) {
        return valueRange != null ? valueRange : ValueRange.of(volume);
    }

    /**
     * {@return whether samples need the gradient (a 2D TF, or shading); otherwise a GPU shader variant without gradient
     * code will do}
     */
    public boolean needsGradient() {
        return transferFunction2D != null || isShaded();
    }

    /** {@return whether composited samples are shaded: shading is set and the scheme composites} */
    public boolean isShaded() {
        return shading != null && !mode.isProjection();
    }

    /** {@return whether the composite is pre-integrated ({@link Classification#PREINTEGRATED})} */
    public boolean isPreIntegrated() {
        return classification == Classification.PREINTEGRATED;
    }

    /** {@return whether front-to-back may stop early: the threshold is below 1} */
    public boolean earlyTermination() {
        return ertThreshold < 1;
    }

    /** Collects settings; {@link #build()} validates them. Setting one transfer function replaces the other. */
    public static final class Builder {
        private CompositingMode mode = CompositingMode.FRONT_TO_BACK;
        private double step = DEFAULT_STEP;
        private double ertThreshold = DEFAULT_ERT_THRESHOLD;
        private boolean jitter;
        private int seed;
        private Rgb background = Rgb.BLACK;
        private int width, height;
        private Camera camera = Camera.defaults();
        private ValueRange valueRange;
        private TransferFunctionImage transferFunction1D, transferFunction2D;
        private GradientSource gradientSource = GradientSource.SHADER;
        private boolean skipEmptySpace = true;
        private boolean projectionEarlyExit = true;
        private Shading shading;
        private Clipping clipping = Clipping.NONE;
        private List<IsoSurface> isoSurfaces = List.of();
        private Classification classification = Classification.MIDPOINT;

        private Builder(int width, int height) {
            this.width = width;
            this.height = height;
        }

        private Builder(RenderSettings s) {
            mode = s.mode;
            step = s.step;
            ertThreshold = s.ertThreshold;
            jitter = s.jitter;
            seed = s.seed;
            background = s.background;
            width = s.width;
            height = s.height;
            camera = s.camera;
            valueRange = s.valueRange;
            transferFunction1D = s.transferFunction1D;
            transferFunction2D = s.transferFunction2D;
            gradientSource = s.gradientSource;
            skipEmptySpace = s.skipEmptySpace;
            projectionEarlyExit = s.projectionEarlyExit;
            shading = s.shading;
            clipping = s.clipping;
            isoSurfaces = s.isoSurfaces;
            classification = s.classification;
        }

        /**
         * Sets the compositing scheme.
         * @param mode the scheme
         * @return this builder
         */
        public Builder mode(CompositingMode mode) {
            this.mode = mode;
            return this;
        }

        /**
         * Sets the sampling step.
         * @param step {@code s} in voxels, positive
         * @return this builder
         */
        public Builder step(double step) {
            this.step = step;
            return this;
        }

        /**
         * Sets the early-termination threshold; 1 disables early termination.
         * @param ertThreshold the threshold in (0, 1]
         * @return this builder
         */
        public Builder ertThreshold(double ertThreshold) {
            this.ertThreshold = ertThreshold;
            return this;
        }

        /**
         * Turns jittered sample offsets on or off.
         * @param jitter whether each pixel offsets its samples by {@link JitterHash#offset}
         * @return this builder
         */
        public Builder jitter(boolean jitter) {
            this.jitter = jitter;
            return this;
        }

        /**
         * Sets the jitter hash's seed.
         * @param seed the seed
         * @return this builder
         */
        public Builder seed(int seed) {
            this.seed = seed;
            return this;
        }

        /**
         * Sets the background colour.
         * @param background {@code B}, channels in [0, 1]
         * @return this builder
         */
        public Builder background(Rgb background) {
            this.background = background;
            return this;
        }

        /**
         * Sets the image size.
         * @param width width in pixels
         * @param height height in pixels
         * @return this builder
         */
        public Builder size(int width, int height) {
            this.width = width;
            this.height = height;
            return this;
        }

        /**
         * Sets the camera.
         * @param camera the orbit camera
         * @return this builder
         */
        public Builder camera(Camera camera) {
            this.camera = camera;
            return this;
        }

        /**
         * Sets the normalization range.
         * @param valueRange the range, or null for the volume's own
         * @return this builder
         */
        public Builder valueRange(ValueRange valueRange) {
            this.valueRange = valueRange;
            return this;
        }

        /**
         * Sets a 1D TF, replacing any TF set before.
         * @param tf the TF, or null for none
         * @return this builder
         */
        public Builder transferFunction1D(TransferFunctionImage tf) {
            transferFunction1D = tf;
            transferFunction2D = null;
            return this;
        }

        /**
         * Sets a 2D TF, replacing any TF set before.
         * @param tf the TF, or null for none
         * @return this builder
         */
        public Builder transferFunction2D(TransferFunctionImage tf) {
            transferFunction2D = tf;
            transferFunction1D = null;
            return this;
        }

        /**
         * Sets where the GPU takes a 2D TF's gradient from.
         * @param gradientSource the source
         * @return this builder
         */
        public Builder gradientSource(GradientSource gradientSource) {
            this.gradientSource = gradientSource;
            return this;
        }

        /**
         * Turns empty-space skipping on or off.
         * @param on whether the GPU leaps over blocks the TF makes fully transparent
         * @return this builder
         */
        public Builder skipEmptySpace(boolean on) {
            skipEmptySpace = on;
            return this;
        }

        /**
         * Sets shading for the composite schemes.
         * @param s the shading, or null for none
         * @return this builder
         */
        public Builder shading(Shading s) {
            shading = s;
            return this;
        }

        /**
         * Turns the projections' early exit on or off.
         * @param on whether MIP (MinIP) rays stop at the largest (smallest) value the data can take
         * @return this builder
         */
        public Builder projectionEarlyExit(boolean on) {
            projectionEarlyExit = on;
            return this;
        }

        /**
         * Sets the crop box and clip planes.
         * @param clipping the clipping; {@link Clipping#NONE} for the whole volume
         * @return this builder
         */
        public Builder clipping(Clipping clipping) {
            this.clipping = clipping;
            return this;
        }

        /**
         * Sets the isosurfaces of {@link CompositingMode#ISO}.
         * @param surfaces one to {@link IsoSurface#MAX_SURFACES} surfaces
         * @return this builder
         */
        public Builder isoSurfaces(List<IsoSurface> surfaces) {
            isoSurfaces = surfaces;
            return this;
        }

        /**
         * Sets the composite's classification.
         * @param classification midpoint (the default) or pre-integrated
         * @return this builder
         */
        public Builder classification(Classification classification) {
            this.classification = classification;
            return this;
        }

        /**
         * {@return the settings}
         * @throws IllegalArgumentException when they do not fit together (see the record's constructor)
         */
        public RenderSettings build() {
            return new RenderSettings(
                    mode,
                    step,
                    ertThreshold,
                    jitter,
                    seed,
                    background,
                    width,
                    height,
                    camera,
                    valueRange,
                    transferFunction1D,
                    transferFunction2D,
                    gradientSource,
                    skipEmptySpace,
                    projectionEarlyExit,
                    shading,
                    clipping,
                    isoSurfaces,
                    classification);
        }
    }
}
