package tiger.render;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.FloatBuffer;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import tiger.core.Effect;
import tiger.core.Framebuffer;
import tiger.core.GLResource;
import tiger.core.Geometry;
import tiger.core.Pass;
import tiger.core.PixelRect;
import tiger.core.ShaderProgram;
import tiger.core.Texture2D;
import tiger.core.Texture3D;
import tiger.core.TextureFormat;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.math.Rgb;
import tiger.math.Rgba;
import tiger.math.Vec3;
import tiger.tf.PiecewiseLinearLookup;
import tiger.tf.TransferFunctionImage;
import tiger.volume.GradientVolume;
import tiger.volume.ValueRange;

/**
 * The GPU ray caster of docs/rendering.md sections 4–5 as a Tiger {@link Effect}: the scheme's ray-casting shader over
 * a full-screen triangle, which writes the composite over the background into a float target, and, when asked
 * ({@link #countRays}), each ray's sample count and empty-space leaps into a second. A frame whose settings did not
 * change runs no pass at all.
 * <p>
 * The thesis rasterized the box's front and back faces into entry- and exit-point targets first. Rasterizers snap
 * vertices to a sub-pixel grid (1/256 pixel on llvmpipe): that moves the interpolated points and the silhouette by
 * about 1e-5 world units, enough for a projection's silhouette pixel to show a value where the exact ray misses,
 * and a box smaller than the grid covers no pixel at all. So each pixel clips its exact ray to the box by the slab
 * test, in float, as the reference does in double; {@code examples/} still draws the two face sets. Everything
 * here runs on the GL thread.
 */
public final class VolumeRenderer implements GLResource {
    /** Above this occupied fraction, leaping costs more than it saves and the variant without it is used. */
    private static final double DENSE = 0.9;
    /** Pre-integration tables kept (2 MB of doubles each at the default size). */
    private static final int KEPT_TABLES = 4;

    private SampledVolume volume;
    private VolumeBox box;
    private final Geometry triangle = Geometry.fullScreenTriangle();
    private final Framebuffer image = new Framebuffer("image", false, TextureFormat.RGBA32F, TextureFormat.RGBA32F);
    private final Texture2D transferFunction = new Texture2D("transferFunction");
    private final Texture2D preIntegrated = new Texture2D("preIntegrated");
    /** Pre-integration tables by TF and step: a view's progressive refinement alternates two steps. */
    private final Map<List<Object>, PreIntegrationTable> tables = new LinkedHashMap<>(8, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<List<Object>, PreIntegrationTable> eldest) {
            return size() > KEPT_TABLES;
        }
    };

    private PreIntegrationTable table; // the frame's
    private PreIntegrationTable uploadedTable;
    private final Map<RaycastVariant, ShaderProgram> programs = new HashMap<>();
    private final Map<RaycastVariant, Pass> raycastPasses = new HashMap<>();
    private ValueRange maxGradientRange;
    private double maxGradient;
    private final Texture3D occupancyTexture = new Texture3D("occupancy");
    private Occupancy occupancy;
    private TexelSpans texelSpans; // a 1D TF's occupancy reads these; a TF drag keeps them
    private BlockGrid skippingBlocks; // the grid of the occupancy or leap bounds last computed
    private Object occupancyKey;
    private final Texture3D leapBoundsTexture = new Texture3D("projectionLeapBounds");
    private Object leapBoundsKey;
    private boolean projectionLeaps;
    private boolean countRays;
    private final Texture3D gradients = new Texture3D("gradients");
    private ValueRange gradientRange;
    private TransferFunctionImage uploadedTf;
    private TransferFunctionImage piecesTf;
    private Optional<PiecewiseLinearLookup> pieces = Optional.empty();
    private Mat4 model = Mat4.identity();
    private OpaqueGeometry geometry;
    private Vec3[] rayOrigin, rayDirection; // the last frame's rays, for its footprint
    private boolean footprint = true;
    private PixelRect drawnRect; // where the last frame's ray pass drew; null for everywhere
    private float[] readback; // the composite read back, reused from frame to frame: megabytes a frame otherwise
    private Effect effect;
    private RaycastVariant variant;
    private Pass raycast;

    /**
     * A renderer of {@code volume}, which must be uploaded; call on the GL thread.
     * @param gl the context's GL, current on this thread
     * @param volume the uploaded volume: one texture or bricks
     */
    public VolumeRenderer(GL3ES3 gl, SampledVolume volume) {
        this.volume = volume;
        this.box = volume.box();
        transferFunction.init(gl);
    }

    /**
     * Renders {@code volume} (uploaded) from now on, in the same context with the same shaders and TF, as a new
     * renderer of it would: frees what belonged to the previous volume (its gradients and occupancy). The textures
     * are the caller's; free the previous one after this call.
     * @param gl the context's GL, current on this thread
     * @param volume the uploaded volume: one texture or bricks
     */
    public void setVolume(GL3ES3 gl, SampledVolume volume) {
        this.volume = volume;
        box = volume.box();
        // passes made for the other kind of volume read textures it has not: they are rebuilt when needed
        raycastPasses.keySet().removeIf(v -> v.bricked() != volume.bricked());
        programs.entrySet().removeIf(e -> {
            boolean other = e.getKey().bricked() != volume.bricked();
            if (other) e.getValue().dispose(gl);
            return other;
        });
        for (Pass p : raycastPasses.values()) volume.bindTo(p);
        gradients.dispose(gl);
        gradientRange = null;
        occupancyTexture.dispose(gl);
        occupancy = null;
        occupancyKey = null;
        texelSpans = null;
        leapBoundsTexture.dispose(gl);
        leapBoundsKey = null;
        maxGradientRange = null;
        variant = null; // the next frame checks its variant's inputs again
    }

    /**
     * Moves the box (rigidly: lengths are measured in the box's own frame); the default is identity.
     * @param model the model matrix, a rigid motion
     */
    public void setModelMatrix(Mat4 model) {
        this.model = model;
    }

    /**
     * Ends each ray at {@code g}'s opaque meshes and composites over their colour (docs/rendering.md section 8), or,
     * with null, renders without geometry (the default). Pixels over the meshes are opaque ({@link #imageWithAlpha}).
     * The geometry is the caller's: draw it ({@link OpaqueGeometry#draw}) with each frame's settings and model matrix
     * before {@link #render}.
     * @param g the geometry, or null
     */
    public void setGeometry(OpaqueGeometry g) {
        geometry = g;
        if (g == null) return;
        for (Map.Entry<RaycastVariant, Pass> e : raycastPasses.entrySet()) {
            if (e.getKey().geometry()) readGeometry(e.getValue());
        }
    }

    /**
     * Uploads precomputed gradients for {@link GradientSource#PRECOMPUTED} (RGBA16_SNORM: the gradient over gmax,
     * and its magnitude, with the grid's ghost layer). Compute them off the GL thread ({@link GradientVolume#compute}
     * reports progress and can be cancelled); the texture is the renderer's and is freed with it.
     * @param gl the context's GL, current on this thread
     * @param g the gradients of the current volume
     * @throws IllegalArgumentException when the volume is rendered as bricks, whose gradients the shader computes
     */
    public void setGradients(GL3ES3 gl, GradientVolume g) {
        if (volume.bricked()) {
            throw new IllegalArgumentException(
                    "a volume rendered as bricks takes its gradients in the shader: use --gradient shader");
        }
        int[] n = volume.dimensions();
        if (g.nx() != n[0] || g.ny() != n[1] || g.nz() != n[2]) {
            throw new IllegalArgumentException("gradients of " + g.nx() + "x" + g.ny() + "x" + g.nz()
                    + " do not fit the volume's " + n[0] + "x" + n[1] + "x" + n[2]);
        }
        gradients.loadData(gl, g.gridX(), g.gridY(), g.gridZ(), TextureFormat.RGBA16_SNORM, g.data());
        gradientRange = g.range();
    }

    /**
     * Renders {@code s}; passes whose inputs did not change are skipped. Call on the GL thread.
     * @param gl the context's GL, current on this thread
     * @param s the settings
     * @return what ran and what was skipped
     */
    public FrameAccount render(GL3ES3 gl, RenderSettings s) {
        return render(gl, s, null);
    }

    /**
     * Renders the pixels of {@code tile} of {@code s}'s image and keeps the others the target holds: tiles that
     * cover the image leave the picture one {@link #render} of {@code s} makes, bit for bit, since each pixel's ray
     * is its own. A caller can so split a long frame into pieces and decide between them whether it is still wanted.
     * @param gl the context's GL, current on this thread
     * @param s the settings
     * @param tile the pixels to render, in GL window coordinates (rows from the bottom), or null for all of them
     * @return what ran and what was skipped
     */
    public FrameAccount render(GL3ES3 gl, RenderSettings s, PixelRect tile) {
        int w = s.width(), h = s.height();
        image.resize(gl, w, h);
        volume.prepareFrame(gl, s, model);
        ValueRange range = s.valueRange() != null ? s.valueRange() : volume.valueRange();
        TransferFunctionImage tf = s.transferFunction2D() != null ? s.transferFunction2D() : s.transferFunction1D();
        boolean composite = !s.mode().isProjection();
        boolean leapInProjection =
                projectionLeaps && s.skipEmptySpace() && s.mode().isExtremeProjection();
        if (s.isPreIntegrated()) {
            PreIntegrationTable.requireFewEnoughPieces(box, s.step());
            preIntegrationTable(s.transferFunction1D(), s.step());
        }
        int occupancyUpdates = s.skipEmptySpace() && composite
                ? updateOccupancy(gl, s, tf, range)
                : leapInProjection ? updateLeapBounds(gl, s.mode(), range) : 0;
        // an isosurface's leaps need consecutive samples in blocks that touch (see iso.glsl): pieces of at most a block
        boolean skip = leapInProjection
                || s.skipEmptySpace()
                        && composite
                        && leapsPay()
                        && (s.mode() != CompositingMode.ISO || s.step() <= smallestBlock());
        selectVariant(
                gl,
                RaycastVariant.of(s, skip, composite ? piecesOf(s.transferFunction1D()) : 0, box.oriented())
                        .withRendererInputs(geometry != null, countRays, volume.bricked()));
        if (geometry != null) setGeometryUniforms(s);
        Camera camera = s.camera();

        double spacing = s.step() * box.referenceStep();
        Vec3 half = box.halfSize();
        // n never exceeds the diagonal's pieces, nor the reference's bound
        int maxSamples =
                (int) Math.min(Math.ceil(2 * half.length() / spacing) + 1, ReferenceRenderer.MAX_SAMPLES_PER_RAY);
        setRays(camera, (double) w / h);
        setClipping(s.clipping(), half);
        raycast.uniforms()
                .setFloat("halfSize", (float) half.x(), (float) half.y(), (float) half.z())
                .setFloat("viewportSize", w, h)
                .setFloat("sampleSpacing", (float) spacing)
                .setFloat("referenceStep", (float) box.referenceStep())
                .setInt("maxSamples", maxSamples)
                .setFloat("grazingLength", (float) box.grazingLength())
                .setFloat("valueMapping", volume.valueMapping(range))
                .setFloat("ertThreshold", (float) s.ertThreshold())
                .setUint("jitterSeed", s.seed())
                .setFloat(
                        "background",
                        (float) s.background().r(),
                        (float) s.background().g(),
                        (float) s.background().b());
        if (variant.precomputedGradient() && !range.equals(gradientRange)) {
            throw new IllegalStateException(
                    "the precomputed gradients were normalized with " + gradientRange + ", the frame uses " + range);
        }
        if (variant.shading()) {
            Shading sh = s.shading();
            Vec3 voxel = box.voxelSize();
            raycast.uniforms()
                    .setFloat("shading", (float) sh.ambient(), (float) sh.diffuse(), (float) sh.specular(), (float)
                            sh.shininess())
                    .setFloat("voxelSize", (float) voxel.x(), (float) voxel.y(), (float) voxel.z());
            if (variant.oriented()) {
                for (int i = 0; i < 3; i++) setVector("normalToWorld[" + i + "]", box.normalToWorld(axis(i)));
            }
        }
        if (variant.precomputedGradient()) {
            // the ghost layer's texel centres lie half a voxel outside the box: p maps to (p·n + 1)/(n + 2)
            int[] n = volume.dimensions();
            raycast.uniforms()
                    .setFloat(
                            "gradientScale",
                            (float) n[0] / (n[0] + 2),
                            (float) n[1] / (n[1] + 2),
                            (float) n[2] / (n[2] + 2))
                    .setFloat("gradientOffset", 1f / (n[0] + 2), 1f / (n[1] + 2), 1f / (n[2] + 2));
        }
        if (variant.tf2D() && !variant.precomputedGradient()) {
            double gmax = maxGradient(range);
            raycast.uniforms().setFloat("inverseMaxGradient", gmax > 0 ? (float) (1 / gmax) : 0f);
        }
        if (variant.projectionEarlyExit()) {
            // where no bounds are known, the frame's range: it normalizes to [0, 1], which holds every clamped value
            ValueRange bounds = volume.valueBounds().orElse(range);
            raycast.uniforms().setFloat("valueBounds", (float) range.normalize(bounds.lo()), (float)
                    range.normalize(bounds.hi()));
        }
        volume.setUniforms(raycast.uniforms());
        if (variant.emptySpaceSkipping()) setSkippingUniforms();
        if (s.mode() == CompositingMode.ISO) setIsoUniforms(s.isoSurfaces());
        if (variant.tfPieces() > 0) setPieceUniforms(pieces.orElseThrow(), variant.tfPieces());
        setFootprint(s, half);
        raycast.region(tile);
        int tfUploads = 0;
        if (tf != null && !tf.equals(uploadedTf)) {
            transferFunction.loadRgba(gl, tf.width(), tf.height(), TextureFormat.RGBA32F, tf.texels());
            uploadedTf = tf;
            tfUploads = 1;
        }
        if (variant.preIntegrated()) {
            if (table != uploadedTable) {
                preIntegrated.loadRgba(gl, table.size(), table.size(), TextureFormat.RGBA32F, table.texels());
                uploadedTable = table;
            }
            float size = table.size();
            raycast.uniforms().setFloat("preIntegratedNodes", (size - 1) / size, 0.5f / size);
        }
        return new FrameAccount(
                effect.render(gl),
                tfUploads,
                occupancyUpdates,
                variant.emptySpaceSkipping(),
                occupancy == null || !composite ? 1 : occupancy.fraction()); // a projection skips nothing
    }

    /** The geometry's depth mapping, once its last draw is known to be this frame's camera and size. */
    private void setGeometryUniforms(RenderSettings s) {
        Framebuffer t = geometry.target();
        if (geometry.camera() == null) {
            throw new IllegalStateException(
                    "the opaque geometry was never drawn: draw it with the frame's settings first");
        }
        if (!s.camera().equals(geometry.camera()) || t.width() != s.width() || t.height() != s.height()) {
            throw new IllegalStateException("the opaque geometry was drawn for " + geometry.camera() + " at "
                    + t.width() + "x" + t.height() + ", the frame is " + s.camera() + " at " + s.width() + "x"
                    + s.height() + ": draw it with the frame's settings first");
        }
        raycast.uniforms().setFloat("geometryDepthMapping", geometry.depthMapping());
    }

    private void readGeometry(Pass p) {
        p.input("geometryColour", geometry.target(), 0).depthInput("geometryDepth", geometry.target());
    }

    /** How many linear pieces make the 1D TF {@code tf} (0: none, or more than a shader evaluates), kept for the last TF. */
    private int piecesOf(TransferFunctionImage tf) {
        if (tf == null) return 0;
        if (!tf.equals(piecesTf)) {
            pieces = PiecewiseLinearLookup.of(tf, RaycastVariant.maxPieces());
            piecesTf = tf;
        }
        return pieces.map(PiecewiseLinearLookup::pieces).orElse(0);
    }

    /** The TF's pieces, padded to the variant's {@code count} with pieces that add nothing. */
    private void setPieceUniforms(PiecewiseLinearLookup p, int count) {
        Rgba start = p.start();
        raycast.uniforms()
                .setFloat("tfStart", (float) start.r(), (float) start.g(), (float) start.b(), (float) start.a());
        for (int i = 0; i < count; i++) {
            boolean used = i < p.pieces();
            Rgba rise = used ? p.rise(i) : new Rgba(0, 0, 0, 0);
            raycast.uniforms()
                    .setFloat("tfRamp[" + i + "]", used ? (float) p.scale(i) : 0f, used ? (float) p.offset(i) : 0f)
                    .setFloat("tfRise[" + i + "]", (float) rise.r(), (float) rise.g(), (float) rise.b(), (float)
                            rise.a());
        }
    }

    /** gmax for {@code range}, kept for the last range only (a window/level drag changes it every frame). */
    private double maxGradient(ValueRange range) {
        if (!range.equals(maxGradientRange)) {
            maxGradient = volume.maxGradient(range);
            maxGradientRange = range;
        }
        return maxGradient;
    }

    /** The table for {@code tf} at {@code step}, integrated unless one of the last few frames had it. */
    private void preIntegrationTable(TransferFunctionImage tf, double step) {
        table = tables.computeIfAbsent(List.of(tf, step), k -> PreIntegrationTable.of(tf, step));
    }

    /**
     * Recomputes the occupancy grid when the TF, its kind, the classification or the value range changed, and
     * uploads it.
     * @return 1 if it was recomputed, else 0
     */
    private int updateOccupancy(GL3ES3 gl, RenderSettings s, TransferFunctionImage tf, ValueRange range) {
        boolean iso = s.mode() == CompositingMode.ISO, twoD = !iso && s.transferFunction2D() != null;
        // what makes a block matter: the TF's opacity, or for isosurfaces the iso-values of the visible surfaces
        double[] isoValues = s.isoSurfaces().stream()
                .filter(i -> i.colour().a() > 0)
                .mapToDouble(IsoSurface::value)
                .toArray();
        boolean pieces = s.isPreIntegrated();
        // a coarser level's samples reach further: its blocks' margins grow (SampledVolume.readReach)
        int margin = (twoD ? BlockGrid.GRADIENT_MARGIN : BlockGrid.VALUE_MARGIN) + volume.readReach();
        BlockGrid blocks = volume.blocks(margin);
        List<Object> key = iso ? List.of(s.isoSurfaces(), range, blocks) : List.of(tf, range, twoD, pieces, blocks);
        if (key.equals(occupancyKey)) return 0;
        occupancy = occupancyOf(blocks, range, tf, iso, isoValues, pieces, twoD);
        occupancyKey = key;
        skippingBlocks = blocks;
        if (!leapsPay()) return 1; // a dense frame runs no leaps: nothing reads the clearance
        ByteBuffer texels = ByteBuffer.allocateDirect(blocks.blockCount())
                .put(occupancy.clearance())
                .flip();
        if (occupancyTexture.id() == 0) {
            occupancyTexture.loadData(
                    gl, blocks.blocksX(), blocks.blocksY(), blocks.blocksZ(), TextureFormat.R8, texels);
            occupancyTexture.setNearestFilter(gl);
        } else {
            occupancyTexture.loadSlices(gl, 0, blocks.blocksZ(), texels);
        }
        return 1;
    }

    /** The blocks that can contribute; none, without a pass over the blocks' ranges, where nothing is visible. */
    private Occupancy occupancyOf(
            BlockGrid blocks,
            ValueRange range,
            TransferFunctionImage tf,
            boolean iso,
            double[] isoValues,
            boolean pieces,
            boolean twoD) {
        if (iso ? isoValues.length == 0 : tf.isTransparent()) return Occupancy.none(blocks);
        if (iso) return Occupancy.ofIsoValues(blocks, range, isoValues);
        if (pieces) return Occupancy.ofPreIntegrated(blocks, range, tf, table);
        if (twoD) return new Occupancy(blocks, range, tf, true, maxGradient(range));
        return Occupancy.ofSpans(spans(blocks, range, tf.width()), tf);
    }

    /** Whether the occupancy is sparse enough for leaps to pay: a denser scene runs the loop without skipping code. */
    private boolean leapsPay() {
        return occupancy.fraction() <= DENSE;
    }

    /** The texel spans of {@code blocks} under {@code range} across {@code width} texels, kept while they hold. */
    private TexelSpans spans(BlockGrid blocks, ValueRange range, int width) {
        if (texelSpans == null || !texelSpans.isFor(blocks, range, width)) {
            texelSpans = new TexelSpans(blocks, range, width);
        }
        return texelSpans;
    }

    /**
     * Recomputes MIP's or MinIP's block bounds ({@link ProjectionLeapBounds}) when the mode or the value range
     * changed, and uploads them as the occupancy the shader reads.
     * @return 1 if they were recomputed, else 0
     */
    private int updateLeapBounds(GL3ES3 gl, CompositingMode mode, ValueRange range) {
        int margin = BlockGrid.VALUE_MARGIN + volume.readReach();
        BlockGrid blocks = volume.blocks(margin);
        List<Object> key = List.of(mode, range, blocks);
        if (key.equals(leapBoundsKey)) return 0;
        float[] bounds = ProjectionLeapBounds.of(blocks, range, mode == CompositingMode.MIP);
        FloatBuffer texels = ByteBuffer.allocateDirect(4 * bounds.length)
                .order(ByteOrder.nativeOrder())
                .asFloatBuffer()
                .put(bounds)
                .flip();
        leapBoundsTexture.loadData(
                gl, blocks.blocksX(), blocks.blocksY(), blocks.blocksZ(), TextureFormat.R32F, texels);
        leapBoundsTexture.setNearestFilter(gl);
        leapBoundsKey = key;
        skippingBlocks = blocks;
        return 1;
    }

    /** Up to four surfaces as {@code isoValues} and {@code isoColours}; the unused ones at -1, which no value crosses. */
    private void setIsoUniforms(List<IsoSurface> surfaces) {
        float[] values = {-1, -1, -1, -1};
        for (int i = 0; i < IsoSurface.MAX_SURFACES; i++) {
            Rgba c = i < surfaces.size() ? surfaces.get(i).colour() : new Rgba(0, 0, 0, 0);
            if (i < surfaces.size()) values[i] = (float) surfaces.get(i).value();
            raycast.uniforms()
                    .setFloat("isoColours[" + i + "]", (float) c.r(), (float) c.g(), (float) c.b(), (float) c.a());
        }
        raycast.uniforms().setFloat("isoValues", values);
    }

    /**
     * Restricts the ray pass to the pixels whose rays can reach the crop box, narrowed to the occupied blocks when
     * the frame leaps ({@link ScreenFootprint}); the others are cleared to what a ray that misses writes: the
     * background with opacity 0, and no samples or leaps. The image is the one without the restriction, bit for bit.
     */
    private void setFootprint(RenderSettings s, Vec3 half) {
        Clipping c = s.clipping();
        double[] lo = new double[3], hi = new double[3];
        float[][] occupied = variant.emptySpaceSkipping() ? occupiedBounds() : null;
        for (int axis = 0; axis < 3; axis++) {
            lo[axis] = c.cropMin().get(axis);
            hi[axis] = c.cropMax().get(axis);
            if (occupied != null) {
                lo[axis] = Math.max(lo[axis], occupied[0][axis]);
                hi[axis] = Math.min(hi[axis], occupied[1][axis]);
            }
        }
        PixelRect rect = new PixelRect(0, 0, 0, 0);
        if (lo[0] < hi[0] && lo[1] < hi[1] && lo[2] < hi[2]) {
            // the corners in the rays' frame: through G, where the box is a parallelepiped
            Vec3[] corners = new Vec3[8];
            for (int corner = 0; corner < 8; corner++) {
                int[] at = {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};
                double[] b = new double[3];
                for (int axis = 0; axis < 3; axis++) {
                    b[axis] = (2 * (at[axis] == 0 ? lo[axis] : hi[axis]) - 1) * half.get(axis);
                }
                corners[corner] = box.pointToWorld(new Vec3(b[0], b[1], b[2]));
            }
            rect = ScreenFootprint.of(
                    rayOrigin,
                    rayDirection,
                    s.camera().distance(),
                    s.camera().orthographic(),
                    corners,
                    s.width(),
                    s.height());
        }
        Rgb b = s.background();
        // the geometry shows outside the volume's footprint too
        drawnRect = !footprint || geometry != null || rect.covers(s.width(), s.height()) ? null : rect;
        raycast.scissor(drawnRect)
                .clearColour(0, new float[] {(float) b.r(), (float) b.g(), (float) b.b(), 0})
                .clearColour(1, new float[] {0, 0, 0, 1});
    }

    /** Turns the footprint off (on by default), to compare the pictures with and without it. */
    void useFootprint(boolean on) {
        footprint = on;
    }

    /** The pixels the last frame's ray pass drew, or null for all of them. */
    PixelRect footprint() {
        return drawnRect;
    }

    /** The shortest edge of the occupancy's blocks, in voxels. */
    private int smallestBlock() {
        return Math.min(
                skippingBlocks.blockSize(0), Math.min(skippingBlocks.blockSize(1), skippingBlocks.blockSize(2)));
    }

    private void setSkippingUniforms() {
        int[] n = volume.dimensions();
        float[] perUnit = new float[3];
        for (int axis = 0; axis < 3; axis++) perUnit[axis] = (float) n[axis] / skippingBlocks.blockSize(axis);
        float[][] occupied = occupiedBounds();
        raycast.uniforms()
                .setFloat("blocksPerUnit", perUnit)
                .setFloat("occupiedMin", occupied[0])
                .setFloat("occupiedMax", occupied[1]);
    }

    /**
     * The box of the occupied blocks in texture coordinates, {@code {min, max}}, as the shader narrows rays to it;
     * with no block occupied, a box at 2 that no ray reaches, so every pixel shows the background after one test.
     * For a projection's leaps the whole box: every block may change a ray's value before the ray has one.
     */
    private float[][] occupiedBounds() {
        float[] lo = new float[3], hi = new float[3];
        int[] n = volume.dimensions();
        for (int axis = 0; axis < 3; axis++) {
            if (variant.mode().isExtremeProjection()) {
                hi[axis] = 1;
            } else if (occupancy.isEmpty()) {
                lo[axis] = 2;
                hi[axis] = 2;
            } else {
                int block = skippingBlocks.blockSize(axis);
                lo[axis] = (float) occupancy.boundsMin(axis) * block / n[axis];
                hi[axis] = Math.min(1f, (float) (occupancy.boundsMax(axis) + 1) * block / n[axis]);
            }
        }
        return new float[][] {lo, hi};
    }

    /**
     * The camera's rays in the box's frame as affine functions of the pixel's NDC, the same formulas as
     * {@link Camera#ray}, computed in double so that the shader's float rays differ from the reference's by
     * rounding only. The footprint keeps them in the frame before {@code G}, where the projection is orthogonal.
     */
    private void setRays(Camera camera, double aspect) {
        Mat4 toLocal = model.inverse();
        Vec3 target = toLocal.transformPoint(Vec3.ZERO); // the look-at point
        Vec3 forward = direction(toLocal, camera.forward()), up = direction(toLocal, camera.up());
        Vec3 right = direction(toLocal, camera.right());
        double d = camera.distance();
        Vec3[] origin, dir;
        if (camera.orthographic()) {
            double half = camera.viewHeight() / 2;
            origin = new Vec3[] {target, right.times(half * aspect), up.times(half)};
            dir = new Vec3[] {forward, Vec3.ZERO, Vec3.ZERO};
        } else {
            // eye + d·(forward + x·r + y·u) = target + d·(x·r + y·u): the crossing needs no subtraction of the eye
            double tanHalf = Math.tan(Math.toRadians(camera.fieldOfView()) / 2);
            origin = new Vec3[] {target, right.times(d * tanHalf * aspect), up.times(d * tanHalf)};
            dir = new Vec3[] {forward, right.times(tanHalf * aspect), up.times(tanHalf)};
        }
        rayOrigin = origin;
        rayDirection = dir;
        for (int i = 0; i < 3; i++) {
            // into the box frame by G^(-1); being linear, the rays stay affine in NDC and keep their t
            setVector("rayOrigin[" + i + "]", box.vectorToBox(origin[i]));
            setVector("rayDirection[" + i + "]", box.vectorToBox(dir[i]));
            if (variant.oriented()) setVector("boxToWorld[" + i + "]", box.pointToWorld(axis(i)));
        }
        raycast.uniforms().setFloat("eyeDistance", (float) d);
    }

    private void setVector(String name, Vec3 v) {
        raycast.uniforms().setFloat(name, (float) v.x(), (float) v.y(), (float) v.z());
    }

    private static Vec3 axis(int i) {
        return new Vec3(i == 0 ? 1 : 0, i == 1 ? 1 : 0, i == 2 ? 1 : 0);
    }

    /**
     * The crop box and clip planes in the box's frame, where the rays are: the crop box scaled from texture
     * coordinates, each world half-space {@code n·x ≤ e} taken through the model matrix {@code x = A·x' + b} to
     * {@code (Aᵀn)·x' ≤ e − n·b}, then through {@code x' = G·b} ({@link VolumeBox#toBoxFrame(ClipPlane)}); the
     * unused planes keep everything.
     */
    private void setClipping(Clipping c, Vec3 half) {
        float[] lo = new float[3], hi = new float[3];
        for (int axis = 0; axis < 3; axis++) {
            lo[axis] = (float) ((2 * c.cropMin().get(axis) - 1) * half.get(axis));
            hi[axis] = (float) ((2 * c.cropMax().get(axis) - 1) * half.get(axis));
        }
        raycast.uniforms().setFloat("cropMin", lo).setFloat("cropMax", hi);
        if (!variant.clipPlanes()) return;
        Vec3 b = model.transformPoint(Vec3.ZERO);
        Vec3[] columns = {
            direction(model, new Vec3(1, 0, 0)),
            direction(model, new Vec3(0, 1, 0)),
            direction(model, new Vec3(0, 0, 1))
        };
        for (int i = 0; i < Clipping.MAX_PLANES; i++) {
            float[] plane = {0, 0, 0, 1};
            if (i < c.planes().size()) {
                ClipPlane p = c.planes().get(i);
                Vec3 n = new Vec3(columns[0].dot(p.normal()), columns[1].dot(p.normal()), columns[2].dot(p.normal()));
                ClipPlane local =
                        box.toBoxFrame(new ClipPlane(n, p.offset() - p.normal().dot(b)));
                for (int axis = 0; axis < 3; axis++)
                    plane[axis] = (float) local.normal().get(axis);
                plane[3] = (float) local.offset();
            }
            raycast.uniforms().setFloat("clipPlanes[" + i + "]", plane);
        }
    }

    private static Vec3 direction(Mat4 m, Vec3 v) {
        return m.transformPoint(v).minus(m.transformPoint(Vec3.ZERO));
    }

    private void selectVariant(GL3ES3 gl, RaycastVariant v) {
        if (v.equals(variant)) return;
        if (v.precomputedGradient() && gradients.id() == 0) {
            throw new IllegalStateException("precomputed gradients asked for, but none were set (setGradients)");
        }
        Pass pass = raycastPasses.get(v);
        if (pass == null) {
            ShaderProgram program = ShaderProgram.load(gl, "common/fullscreen.vert", v.fragmentShader(), v.defines());
            programs.put(v, program);
            pass = new Pass("raycast " + v.mode().cliName(), program, triangle, image);
            volume.bindTo(pass);
            if (v.tf1D() || v.tf2D()) pass.input("transferFunction", transferFunction);
            if (v.precomputedGradient()) pass.input("gradients", gradients);
            if (v.preIntegrated()) pass.input("preIntegrated", preIntegrated);
            if (v.emptySpaceSkipping()) {
                pass.input("occupancy", v.mode().isExtremeProjection() ? leapBoundsTexture : occupancyTexture);
            }
            if (!v.statistics()) pass.outputs(1); // the statistics target keeps what it held
            if (v.geometry()) readGeometry(pass);
            raycastPasses.put(v, pass);
        }
        variant = v;
        raycast = pass;
        effect = new Effect().add(raycast);
    }

    /** The shader variant of the last frame (null before the first). */
    RaycastVariant variant() {
        return variant;
    }

    /** Makes the next {@link #render} run every pass even if nothing changed (to time frames, or after a context loss). */
    public void invalidate() {
        if (effect != null) effect.invalidate();
    }

    /**
     * {@return the last frame's composite as float RGB, {@code 3·w·h} values, rows top first, before quantization}
     * @param gl the context's GL, current on this thread
     */
    public float[] rgb(GL3ES3 gl) {
        float[] rgba = image.readFloats(gl, 0);
        float[] rgb = new float[rgba.length / 4 * 3];
        for (int i = 0, o = 0; i < rgba.length; i += 4) {
            rgb[o++] = rgba[i];
            rgb[o++] = rgba[i + 1];
            rgb[o++] = rgba[i + 2];
        }
        return rgb;
    }

    /**
     * {@return the last frame as the contract's 8-bit RGB image}
     * @param gl the context's GL, current on this thread
     */
    public BufferedImage image(GL3ES3 gl) {
        return quantized(gl, false);
    }

    /**
     * The last frame as {@link #image} with the composite's opacity as alpha, {@code round(255·clamp(A, 0, 1))}, in
     * a premultiplied ARGB image: over the default black background its colour is the composite's premultiplied
     * colour, so drawing it over another picture composites the volume there.
     * @param gl the context's GL, current on this thread
     * @return the image
     */
    public BufferedImage imageWithAlpha(GL3ES3 gl) {
        return quantized(gl, true);
    }

    private BufferedImage quantized(GL3ES3 gl, boolean withAlpha) {
        float[] rgba = readback = image.readFloats(gl, 0, readback);
        return ReferenceResult.quantized(image.width(), image.height(), i -> rgba[i], withAlpha);
    }

    /**
     * Whether MIP and MinIP frames with {@link RenderSettings#skipEmptySpace} leap over blocks that cannot change the
     * ray's value ({@link ProjectionLeapBounds}); the image is the same either way, bit for bit. Off by default: on
     * llvmpipe the leap test costs about as much as a projection's sample, and on the engine at 512² MIP took 1.6×
     * fewer samples but 20–23% more time (docs/benchmarks.md, Skipping).
     * @param on whether to leap
     */
    public void useProjectionLeaps(boolean on) {
        projectionLeaps = on;
    }

    /**
     * Whether frames from now on count each ray's samples and leaps into the statistics target, for
     * {@link #statistics}; off by default, which saves one float target write per pixel.
     * @param on whether to count
     */
    public void countRays(boolean on) {
        countRays = on;
    }

    /**
     * Renders {@code s} once with its rays counted, whatever {@link #countRays} says for other frames, and reads the
     * counts back.
     * @param gl the context's GL, current on this thread
     * @param s the settings
     * @return the frame's samples and empty-space leaps over all rays
     */
    public RayStatistics countedFrame(GL3ES3 gl, RenderSettings s) {
        boolean was = countRays;
        countRays = true;
        try {
            render(gl, s);
            return statistics(gl);
        } finally {
            countRays = was;
        }
    }

    /**
     * {@return the last frame's samples and empty-space leaps over all rays, read back from the statistics target}
     * @param gl the context's GL, current on this thread
     * @throws IllegalStateException when the last frame did not count them ({@link #countRays})
     */
    public RayStatistics statistics(GL3ES3 gl) {
        if (variant == null || !variant.statistics()) {
            throw new IllegalStateException("the last frame did not count its rays' samples: turn counting on"
                    + " (countRays) before rendering the frame to read");
        }
        float[] stats = image.readFloats(gl, 1);
        long samples = 0, leaps = 0;
        for (int i = 0; i < stats.length; i += 4) {
            samples += (long) stats[i];
            leaps += (long) stats[i + 1];
        }
        return new RayStatistics(samples, leaps);
    }

    /** {@return the target holding the composite (attachment 0), for display} */
    public Framebuffer target() {
        return image;
    }

    /** Frees every GL object the renderer made (not the volume's texture); a second call does nothing. */
    @Override
    public void dispose(GL3ES3 gl) {
        image.dispose(gl);
        transferFunction.dispose(gl);
        preIntegrated.dispose(gl);
        tables.clear();
        table = null;
        uploadedTable = null;
        occupancyTexture.dispose(gl);
        leapBoundsTexture.dispose(gl);
        gradients.dispose(gl);
        gradientRange = null;
        occupancyKey = null;
        leapBoundsKey = null;
        triangle.dispose(gl);
        for (ShaderProgram p : programs.values()) p.dispose(gl);
        programs.clear();
        raycastPasses.clear();
        variant = null;
        uploadedTf = null;
        piecesTf = null;
        pieces = Optional.empty();
    }
}
