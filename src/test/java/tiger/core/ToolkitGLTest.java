package tiger.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GL3ES3;
import java.util.Map;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The toolkit rendering for real on Mesa, on whichever route this JVM has (./tiger test runs both). */
@Tag("gl")
class ToolkitGLTest {

    @Test
    void floatTargetKeepsWhatAnEightBitTargetRounds() throws Exception {
        float value = 0.3f / 255f; // rounds to 0 in 8 bits
        float[][] read = GLTestContext.get().call(gl -> {
            float[] f = drawConstant(gl, TextureFormat.RGBA32F, value);
            float[] b = drawConstant(gl, TextureFormat.RGBA8, value);
            return new float[][] {f, b};
        });
        assertEquals(value, read[0][0], 1e-9, "RGBA32F keeps the value exactly");
        assertEquals(0f, read[1][0], "RGBA8 rounds it to 0");
    }

    private static float[] drawConstant(GL3ES3 gl, TextureFormat format, float value) {
        ShaderProgram program = ShaderProgram.load(gl, "common/fullscreen.vert", "test/constant.frag", Map.of());
        Geometry triangle = Geometry.fullScreenTriangle();
        Framebuffer target = new Framebuffer("constant", false, format);
        try {
            target.resize(gl, 3, 2);
            Pass pass = new Pass("constant", program, triangle, target);
            pass.uniforms().setFloat("colour", value, value, value, 1);
            assertTrue(pass.render(gl));
            GLErrors.check(gl, "constant pass");
            return target.readFloats(gl, 0);
        } finally {
            target.dispose(gl);
            triangle.dispose(gl);
            program.dispose(gl);
        }
    }

    @Test
    void syntaxErrorNamesFileAndLine() throws Exception {
        ShaderException e = assertThrows(
                ShaderException.class,
                () -> GLTestContext.get()
                        .run(gl ->
                                ShaderProgram.load(gl, "common/fullscreen.vert", "test/syntax_error.frag", Map.of())));
        assertTrue(e.getMessage().contains("shaders/test/syntax_error.frag:"), e.getMessage());
        assertTrue(e.getMessage().matches("(?s).*shaders/test/syntax_error\\.frag:[45]\\b.*"), e.getMessage());
    }

    @Test
    void errorInIncludedPieceNamesThePiece() throws Exception {
        ShaderException e = assertThrows(
                ShaderException.class,
                () -> GLTestContext.get()
                        .run(gl -> ShaderProgram.load(
                                gl, "common/fullscreen.vert", "test/broken_main.frag", Map.of("UNUSED", "1"))));
        assertTrue(e.getMessage().contains("shaders/test/broken_piece.glsl:4"), e.getMessage());
    }

    @Test
    void missingShaderFileIsNamed() throws Exception {
        ShaderException e = assertThrows(
                ShaderException.class,
                () -> GLTestContext.get()
                        .run(gl -> ShaderProgram.load(gl, "common/fullscreen.vert", "test/no_such.frag", Map.of())));
        assertTrue(e.getMessage().contains("shaders/test/no_such.frag"), e.getMessage());
    }

    @Test
    void effectSkipsUnchangedPassesAndRerunsAfterUniformChange() throws Exception {
        GLTestContext.get().run(gl -> {
            ShaderProgram program = ShaderProgram.load(gl, "common/fullscreen.vert", "test/constant.frag", Map.of());
            Geometry triangle = Geometry.fullScreenTriangle();
            Framebuffer first = new Framebuffer("first", false, TextureFormat.RGBA16F);
            Framebuffer second = new Framebuffer("second", false, TextureFormat.RGBA16F);
            try {
                first.resize(gl, 4, 4);
                second.resize(gl, 4, 4);
                Pass a = new Pass("a", program, triangle, first);
                Pass b = new Pass("b", program, triangle, second).input("unused", first, 0);
                a.uniforms().setFloat("colour", 1, 0, 0, 1);
                b.uniforms().setFloat("colour", 0, 1, 0, 1);
                Effect effect = new Effect().add(a).add(b);
                assertEquals(2, effect.render(gl).passesRun());
                Effect.FrameReport again = effect.render(gl);
                assertEquals(0, again.passesRun(), "nothing changed");
                assertEquals(2, again.passesSkipped());
                a.uniforms().setFloat("colour", 1, 0, 0, 1);
                assertEquals(0, effect.render(gl).passesRun(), "setting the same value is no change");
                a.uniforms().setFloat("colour", 0, 0, 1, 1);
                Effect.FrameReport changed = effect.render(gl);
                assertEquals(2, changed.passesRun(), "a changed, and b reads a's output");
                b.uniforms().setFloat("colour", 1, 1, 1, 1);
                assertEquals(java.util.List.of("b"), effect.render(gl).ran());
                second.resize(gl, 5, 4);
                assertEquals(java.util.List.of("b"), effect.render(gl).ran(), "a new target size reruns the pass");
            } finally {
                first.dispose(gl);
                second.dispose(gl);
                triangle.dispose(gl);
                program.dispose(gl);
            }
            return null;
        });
    }

    /** Two passes that take turns on one target: each must draw again when the other drew there last. */
    @Test
    void aPassRedrawsATargetAnotherPassDrewInto() throws Exception {
        GLTestContext.get().run(gl -> {
            ShaderProgram program = ShaderProgram.load(gl, "common/fullscreen.vert", "test/constant.frag", Map.of());
            Geometry triangle = Geometry.fullScreenTriangle();
            Framebuffer shared = new Framebuffer("shared", false, TextureFormat.RGBA32F);
            try {
                shared.resize(gl, 2, 2);
                Pass red = new Pass("red", program, triangle, shared);
                Pass green = new Pass("green", program, triangle, shared);
                red.uniforms().setFloat("colour", 1, 0, 0, 1);
                green.uniforms().setFloat("colour", 0, 1, 0, 1);
                assertTrue(red.render(gl));
                assertTrue(!red.render(gl), "its own picture is still there");
                assertTrue(green.render(gl));
                assertTrue(red.render(gl), "green drew last");
                assertEquals(1f, shared.readFloats(gl, 0)[0], "red again, not green");
                shared.dispose(gl);
                shared.resize(gl, 2, 2);
                assertTrue(red.render(gl), "new storage of the same size holds nothing drawn");
            } finally {
                shared.dispose(gl);
                triangle.dispose(gl);
                program.dispose(gl);
            }
            return null;
        });
    }

    @Test
    void disposeFreesEveryObjectAndTwiceIsHarmless() throws Exception {
        GLTestContext.get().run(gl -> {
            GLObjectCounter counter = GLObjectCounter.of(gl);
            int before = counter.total();
            ShaderProgram program = ShaderProgram.load(gl, "common/fullscreen.vert", "test/constant.frag", Map.of());
            Geometry cube = Geometry.unitCube();
            Framebuffer target = new Framebuffer("withDepth", true, TextureFormat.RGBA8, TextureFormat.RGBA32F);
            Texture3D volume = new Texture3D("v");
            target.resize(gl, 8, 8);
            volume.loadData(gl, 3, 4, 5, TextureFormat.R16);
            new Pass("cube", program, cube, target).render(gl);
            assertNotEquals(before, counter.total());
            for (int i = 0; i < 2; i++) {
                program.dispose(gl);
                cube.dispose(gl);
                target.dispose(gl);
                volume.dispose(gl);
            }
            assertEquals(before, counter.total(), counter.toString());
            GLErrors.check(gl, "dispose");
            return null;
        });
    }

    @Test
    void tooLargeVolumeIsRefusedClearly() throws Exception {
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class,
                () -> GLTestContext.get().run(gl -> {
                    Texture3D t = new Texture3D("huge");
                    try {
                        t.loadData(gl, Texture3D.maxSize(gl) + 1, 1, 1, TextureFormat.R8);
                    } finally {
                        t.dispose(gl);
                    }
                    return null;
                }));
        assertTrue(e.getMessage().contains("GL_MAX_3D_TEXTURE_SIZE"), e.getMessage());
    }

    @Test
    void routeIsReported() throws Exception {
        GLInfo info = GLTestContext.get().info();
        assertEquals(System.getenv("DISPLAY") == null ? GLRoute.EGL_ES : GLRoute.DESKTOP_GL, info.route());
        assertTrue(info.version() != null && !info.version().isEmpty());
    }
}
