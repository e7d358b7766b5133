// Front-to-back compositing (RENDER_CONTRACT section 5), stopping once the accumulated opacity reaches the
// threshold (the thesis tested the sample's opacity instead, which never stops on faint material).
#include "raycast/ray.glsl"
#include "raycast/sample.glsl"
#include "raycast/classification.glsl"
#include "raycast/output.glsl"
#ifdef EMPTY_SPACE_SKIPPING
#include "raycast/skipping.glsl"
#endif

uniform float ertThreshold;

void main() {
    loadTransferFunction();
    Ray r;
    vec3 colour = vec3(0.0);
    float alpha = 0.0;
    int taken = 0, leaps = 0;
    int k = 0, last = -1, lookAgain = 0;
    if (setUpRay(r)) {
        last = r.n - 1;
#ifdef EMPTY_SPACE_SKIPPING
        if (!clipToOccupied(r, k, last)) last = -1;
#endif
    }
    // every iteration takes a sample or leaps, and both advance k: at most n iterations
    for (int i = 0; i < r.n && k <= last; i++) {
        vec3 p = samplePoint(r, k);
#ifdef EMPTY_SPACE_SKIPPING
        if (k >= lookAgain) { // the occupancy is looked up once per block the ray enters
            ivec2 go = leap(r, k, p, 1);
            lookAgain = go.y;
            if (go.x != k) {
                k = go.x;
                leaps++;
                continue;
            }
        }
#endif
        vec4 s = classify(p, r.direction);
        float a = correctOpacity(s.a, r.exponent);
        colour += (1.0 - alpha) * a * s.rgb;
        alpha += (1.0 - alpha) * a;
        taken++;
        k++;
#ifdef EARLY_TERMINATION
        if (alpha >= ertThreshold) break;
#endif
    }
    writePixel(colour, alpha, taken, leaps);
}
