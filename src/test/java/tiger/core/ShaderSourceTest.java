package tiger.core;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import org.junit.jupiter.api.Test;

class ShaderSourceTest {
    @Test
    void aQuotedDefineNamesTheFileOfAnIncludeAndIsNotWritten() {
        ShaderSource s = ShaderSource.load(
                "raycast/raycast.frag",
                "#version 330 core\n",
                Map.of("COMPOSITING", "\"raycast/compositing/mip.glsl\"", "TF_1D", "1"));
        assertTrue(s.text().contains("c.m = max(c.m, sampleValue(p));"), "the named piece is included");
        assertTrue(s.text().contains("#define TF_1D 1"));
        assertFalse(s.text().contains("COMPOSITING \""), "GLSL has no strings: the selector is not a #define");
        assertTrue(s.mapLog("0:3(1): error").startsWith("shaders/raycast/raycast.frag:3"));
    }

    @Test
    void anIncludeOfAnUndefinedNameSaysWhereAndWhatToDefine() {
        ShaderException e =
                assertThrows(ShaderException.class, () -> ShaderSource.load("raycast/raycast.frag", "", Map.of()));
        assertTrue(
                e.getMessage().matches("shaders/raycast/raycast\\.frag:\\d+: #include COMPOSITING names no file.*"),
                e.getMessage());
    }
}
