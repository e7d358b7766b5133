package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

class JitterHashTest {
    /** Known answers from an independent implementation with explicit 32-bit masks (Python). */
    @Test
    void matchesKnownAnswers() {
        assertEquals(129708002, JitterHash.pcg(0));
        assertEquals((int) 2831084092L, JitterHash.pcg(1));
        assertEquals((int) 4272394698L, JitterHash.pcg(123456789));
        assertEquals((int) 3861530882L, JitterHash.pcg(-1));
        assertEquals(0.030199944972991943, JitterHash.offset(0, 0, 0));
        assertEquals(0.3842817544937134, JitterHash.offset(17, 42, 7));
        assertEquals(0.7760449647903442, JitterHash.offset(255, 255, 123456));
    }

    @Test
    void offsetsLieInTheUnitIntervalWithMeanNearOneHalf() {
        double sum = 0, sumSquares = 0;
        int n = 0;
        for (int py = 0; py < 256; py++) {
            for (int px = 0; px < 256; px++) {
                double j = JitterHash.offset(px, py, 5);
                assertTrue(j >= 0 && j < 1, "offset " + j);
                assertEquals(j, (float) j, "exact in a float, as the shader computes it");
                sum += j;
                sumSquares += j * j;
                n++;
            }
        }
        double mean = sum / n;
        assertEquals(0.5, mean, 0.005);
        assertEquals(1 / 12.0, sumSquares / n - mean * mean, 0.002);
    }

    @Test
    void seedChangesTheOffsets() {
        assertTrue(JitterHash.offset(3, 4, 0) != JitterHash.offset(3, 4, 1));
    }

    @Test
    void glslTwinUsesTheSameConstants() throws IOException {
        String glsl;
        try (InputStream in = JitterHash.class.getResourceAsStream("/shaders/common/hash.glsl")) {
            assertNotNull(in, "shaders/common/hash.glsl on the class path");
            glsl = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        for (String piece : new String[] {
            "float jitterOffset(uvec2 pixel, uint seed)",
            "747796405u",
            "2891336453u",
            "277803737u",
            "(s >> 28u) + 4u",
            "(w >> 22u) ^ w",
            "65536u",
            "2654435769u",
            ">> 8u) / 16777216.0"
        }) {
            assertTrue(glsl.contains(piece), "hash.glsl contains " + piece);
        }
    }
}
