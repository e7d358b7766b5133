package tiger.core;

import com.jogamp.opengl.GL3ES3;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLProfile;
import com.jogamp.opengl.awt.GLJPanel;
import java.awt.BorderLayout;
import java.util.Map;
import java.util.function.Consumer;
import javax.swing.JPanel;

/**
 * A Swing component showing a {@link GLScene}: a {@link GLJPanel} on the desktop GL 3.3 core profile whose frame is
 * the scene's framebuffer drawn through a full-screen triangle, scaled to fit. It draws only when asked ({@link #requestFrame})
 * or when Swing repaints it, so an idle view costs nothing. Removing it from its window destroys the context
 * (the scene is disposed); adding it again recreates it and the scene is initialized anew.
 */
public final class SwingGLView extends JPanel {
    private static final long serialVersionUID = 1L;

    private final transient GLScene scene;
    /** The GL surface the frames are drawn on. */
    private final GLJPanel panel;

    private transient Consumer<Throwable> errorHandler = Throwable::printStackTrace;

    /**
     * A view that shows {@code scene}.
     * @param scene what to render; initialized and disposed with the view's context
     */
    public SwingGLView(GLScene scene) {
        super(new BorderLayout());
        this.scene = scene;
        GLCapabilities caps = new GLCapabilities(GLProfile.get(GLProfile.GL3));
        panel = new GLJPanel(caps);
        panel.setAutoSwapBufferMode(true);
        // GLJPanel's own flip of the GL image fails on a core profile (it queues GL_INVALID_OPERATION and shows
        // black on Mesa); the present shader writes the frame upside down instead
        panel.setSkipGLOrientationVerticalFlip(true);
        panel.addGLEventListener(new Presenter());
        add(panel, BorderLayout.CENTER);
    }

    /**
     * Where errors thrown on the GL thread go (they are printed by default).
     * @param handler receives each error, on the GL thread
     */
    public void setErrorHandler(Consumer<Throwable> handler) {
        errorHandler = handler;
    }

    /**
     * The component that receives the mouse and keyboard: listeners for the view go here.
     * @return the GL surface
     */
    public java.awt.Component surface() {
        return panel;
    }

    /** Asks for a new frame; cheap to call often, Swing coalesces repaints. */
    public void requestFrame() {
        panel.repaint();
    }

    /**
     * Runs {@code work} on the GL thread with the context current, before the next frame.
     * @param work what to run
     */
    public void invoke(Consumer<GL3ES3> work) {
        panel.invoke(false, drawable -> {
            work.accept(drawable.getGL().getGL3ES3());
            return true;
        });
    }

    private final class Presenter implements GLEventListener {
        private ShaderProgram program;
        private Geometry triangle;

        @Override
        public void init(GLAutoDrawable drawable) {
            GL3ES3 gl = drawable.getGL().getGL3ES3();
            try {
                program = ShaderProgram.load(gl, "common/fullscreen.vert", "common/present.frag", Map.of());
                triangle = Geometry.fullScreenTriangle();
                scene.init(gl);
            } catch (RuntimeException e) {
                errorHandler.accept(e);
            }
        }

        @Override
        public void display(GLAutoDrawable drawable) {
            GL3ES3 gl = drawable.getGL().getGL3ES3();
            int w = drawable.getSurfaceWidth(), h = drawable.getSurfaceHeight();
            if (w <= 0 || h <= 0 || program == null) return;
            try {
                Framebuffer frame = scene.render(gl, w, h);
                Framebuffer.bindDefault(gl);
                gl.glViewport(0, 0, w, h);
                program.use(gl);
                frame.colour(0).bind(gl, 0);
                gl.glUniform1i(program.location(gl, "image"), 0);
                gl.glUniform2f(program.location(gl, "viewportSize"), w, h);
                gl.glUniform2f(program.location(gl, "frameSize"), frame.width(), frame.height());
                triangle.draw(gl);
                gl.glUseProgram(0);
            } catch (RuntimeException e) {
                errorHandler.accept(e);
            }
        }

        @Override
        public void reshape(GLAutoDrawable drawable, int x, int y, int width, int height) {}

        @Override
        public void dispose(GLAutoDrawable drawable) {
            GL3ES3 gl = drawable.getGL().getGL3ES3();
            scene.dispose(gl);
            if (triangle != null) triangle.dispose(gl);
            if (program != null) program.dispose(gl);
            triangle = null;
            program = null;
        }
    }
}
