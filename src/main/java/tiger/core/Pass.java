package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES3;
import com.jogamp.opengl.GL3ES3;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.function.Supplier;

/**
 * One draw: a program, a geometry, named input textures bound to samplers, {@link Uniforms}, a target framebuffer
 * and the GL state the draw needs. A pass does not own these; whoever builds the {@link Effect} does.
 * <p>
 * {@link #render} draws when what it would draw differs from what its target holds now, and skips otherwise: it
 * skips only if its own last draw is still what the target holds (no other pass drew there since, and the target
 * was not rebuilt), and nothing it reads changed since then — the same program, geometry, target size, GL state
 * and uniform values, and every input texture at the revision it had then. Passes that share a target, such as
 * cached shader variants of one renderer, therefore never leave another's picture on screen.
 */
public final class Pass {
    /** Which faces to cull. */
    public enum Cull {
        /** Draw both faces. */
        NONE,
        /** Cull back faces. */
        BACK,
        /** Cull front faces. */
        FRONT
    }

    private final String name;
    private final ShaderProgram program;
    private final Geometry geometry;
    private final Framebuffer target;
    private final Map<String, Supplier<Texture>> inputs = new LinkedHashMap<>();
    private final Uniforms uniforms = new Uniforms();
    private Cull cull = Cull.NONE;
    private float[] clearColour = {0, 0, 0, 0};
    private final Map<Integer, float[]> attachmentClears = new LinkedHashMap<>();
    private PixelRect scissor;
    private PixelRect region;
    private int outputs; // colour attachments drawn and cleared, from the first; 0 for all
    private List<Object> lastRun;
    /** The target's {@link Framebuffer#contents()} right after this pass last drew. */
    private long drawnContents = -1;

    /**
     * A pass that draws {@code geometry} with {@code program} into {@code target}.
     * @param name the debug name
     * @param program the shaders
     * @param geometry what to draw
     * @param target where to draw
     */
    public Pass(String name, ShaderProgram program, Geometry geometry, Framebuffer target) {
        this.name = Objects.requireNonNull(name);
        this.program = Objects.requireNonNull(program);
        this.geometry = Objects.requireNonNull(geometry);
        this.target = Objects.requireNonNull(target);
    }

    /**
     * Binds {@code texture} to the sampler uniform {@code sampler}.
     * @param sampler the sampler uniform's name
     * @param texture the texture
     * @return this pass
     */
    public Pass input(String sampler, Texture texture) {
        Objects.requireNonNull(texture);
        inputs.put(sampler, () -> texture);
        return this;
    }

    /**
     * Binds colour attachment {@code i} of {@code source}, resolved at each render (it may be rebuilt by a resize).
     * @param sampler the sampler uniform's name
     * @param source the framebuffer another pass draws
     * @param i the colour attachment
     * @return this pass
     */
    public Pass input(String sampler, Framebuffer source, int i) {
        inputs.put(sampler, () -> source.colour(i));
        return this;
    }

    /**
     * Binds the depth attachment of {@code source}, resolved at each render (it may be rebuilt by a resize).
     * @param sampler the sampler uniform's name
     * @param source the framebuffer another pass (or the host) draws
     * @return this pass
     */
    public Pass depthInput(String sampler, Framebuffer source) {
        inputs.put(sampler, source::depth);
        return this;
    }

    /** {@return the uniform values this pass sets before drawing} */
    public Uniforms uniforms() {
        return uniforms;
    }

    /**
     * Sets the faces to cull (default none).
     * @param c the faces
     * @return this pass
     */
    public Pass cull(Cull c) {
        cull = Objects.requireNonNull(c);
        return this;
    }

    /**
     * The colour the target is cleared to before the draw; null keeps the target's contents.
     * @param rgba four values, or null
     * @return this pass
     */
    public Pass clearColour(float[] rgba) {
        clearColour = rgba == null ? null : rgba.clone();
        return this;
    }

    /**
     * The colour attachment {@code i} is cleared to, instead of {@link #clearColour}'s, when the target is cleared.
     * @param i the colour attachment
     * @param rgba four values
     * @return this pass
     */
    public Pass clearColour(int i, float[] rgba) {
        attachmentClears.put(i, rgba.clone());
        return this;
    }

    /**
     * Draws only inside {@code rect} (the target is still cleared whole, or all its {@link #region}); null, the
     * default, draws everywhere.
     * @param rect the pixels to draw, in window coordinates
     * @return this pass
     */
    public Pass scissor(PixelRect rect) {
        scissor = rect;
        return this;
    }

    /**
     * Clears and draws only inside {@code rect}, and keeps what the target holds elsewhere: the pixels there become
     * what a run over the whole target would make them, so runs over pieces that cover the target make the whole
     * picture (each fragment being its own). Lets an owner split a long draw and decide between the pieces whether to
     * go on. With a {@link #scissor}, the draw is restricted to both. Null, the default, for the whole target.
     * @param rect the pixels to clear and draw, in window coordinates, or null
     * @return this pass
     */
    public Pass region(PixelRect rect) {
        region = rect;
        return this;
    }

    /**
     * Draws into (and clears) only the first {@code n} colour attachments of the target; the others keep what they
     * held. 0, the default, draws into all of them.
     * @param n how many attachments, from the first
     * @return this pass
     */
    public Pass outputs(int n) {
        if (n < 0) throw new IllegalArgumentException("pass '" + name + "': outputs must be ≥ 0, got " + n);
        outputs = n;
        return this;
    }

    /** {@return the debug name} */
    public String name() {
        return name;
    }

    /** {@return the framebuffer this pass draws into} */
    public Framebuffer target() {
        return target;
    }

    /** Forgets the last run, so the next {@link #render} draws. */
    public void invalidate() {
        lastRun = null;
    }

    /**
     * Whether {@link #render} would skip: the target still holds this pass's last draw of the same state.
     * @return whether the pass would skip
     */
    public boolean isCurrent() {
        return lastRun != null
                && target.id() != 0
                && target.contents() == drawnContents
                && readState().equals(lastRun);
    }

    /**
     * Draws into the target unless it already holds what this pass would draw (see the class comment).
     * @return whether it drew
     * @param gl the context's GL, current on this thread
     */
    public boolean render(GL3ES3 gl) {
        if (isCurrent()) return false;
        int drawn = outputs == 0 ? target.colourCount() : outputs;
        target.bind(gl, drawn);
        if (region != null) {
            gl.glEnable(GL.GL_SCISSOR_TEST); // glClear keeps to the scissor too
            gl.glScissor(region.x(), region.y(), region.width(), region.height());
        }
        if (clearColour != null) {
            for (int i = 0; i < drawn; i++) {
                gl.glClearBufferfv(GL2ES3.GL_COLOR, i, attachmentClears.getOrDefault(i, clearColour), 0);
            }
            gl.glClear(GL.GL_DEPTH_BUFFER_BIT);
        }
        PixelRect area = scissor == null ? region : region == null ? scissor : region.intersection(scissor);
        if (area != null) {
            gl.glEnable(GL.GL_SCISSOR_TEST);
            gl.glScissor(area.x(), area.y(), area.width(), area.height());
        }
        program.use(gl);
        int unit = 0;
        for (Map.Entry<String, Supplier<Texture>> e : inputs.entrySet()) {
            e.getValue().get().bind(gl, unit);
            int loc = program.location(gl, e.getKey());
            if (loc >= 0) gl.glUniform1i(loc, unit);
            unit++;
        }
        uniforms.apply(gl, program);
        if (cull != Cull.NONE) {
            gl.glEnable(GL.GL_CULL_FACE);
            gl.glCullFace(cull == Cull.BACK ? GL.GL_BACK : GL.GL_FRONT);
        }
        geometry.draw(gl);
        gl.glDisable(GL.GL_CULL_FACE); // leave the defaults for the next pass
        gl.glDisable(GL.GL_SCISSOR_TEST);
        gl.glUseProgram(0);
        Framebuffer.bindDefault(gl);
        target.rendered();
        // read after the draw: an input that is also the target has a new revision now, and must not re-trigger
        lastRun = readState();
        drawnContents = target.contents();
        return true;
    }

    private List<Object> readState() {
        List<Object> s = new ArrayList<>();
        s.add(program);
        s.add(geometry);
        s.add(target.id());
        s.add(target.width());
        s.add(target.height());
        s.add(uniforms.revision());
        s.add(cull);
        s.add(
                clearColour == null
                        ? List.of()
                        : List.of(clearColour[0], clearColour[1], clearColour[2], clearColour[3]));
        for (Map.Entry<Integer, float[]> c : attachmentClears.entrySet()) {
            s.add(c.getKey());
            for (float v : c.getValue()) s.add(v);
        }
        s.add(scissor == null ? List.of() : scissor);
        s.add(region == null ? List.of() : region);
        s.add(outputs);
        for (Supplier<Texture> in : inputs.values()) {
            Texture t = in.get();
            s.add(t);
            s.add(t.id());
            s.add(t.revision());
        }
        return s;
    }
}
