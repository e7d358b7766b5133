// Front-to-back compositing (RENDER_CONTRACT section 5), stopping once the accumulated opacity reaches the
// threshold (the thesis tested the sample's opacity instead, which never stops on faint material).
#include "raycast/ray.glsl"
#include "raycast/sample.glsl"
#include "raycast/classification.glsl"
#include "raycast/output.glsl"

uniform float ertThreshold;

void main() {
    Ray r;
    vec3 colour = vec3(0.0);
    float alpha = 0.0;
    int k = 0;
    if (setUpRay(r)) {
        for (; k < r.n; k++) {
            vec3 p = samplePoint(r, k);
            vec4 s = classify(p, sampleValue(p));
            float a = correctOpacity(s.a, r.exponent);
            colour += (1.0 - alpha) * a * s.rgb;
            alpha += (1.0 - alpha) * a;
#ifdef EARLY_TERMINATION
            if (alpha >= ertThreshold) {
                k++;
                break;
            }
#endif
        }
    }
    writePixel(colour, alpha, k);
}
