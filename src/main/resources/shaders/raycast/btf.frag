// Back-to-front compositing (RENDER_CONTRACT section 5): from the exit point towards the eye, "over" each step.
#include "raycast/ray.glsl"
#include "raycast/sample.glsl"
#include "raycast/classification.glsl"
#include "raycast/output.glsl"
#ifdef EMPTY_SPACE_SKIPPING
#include "raycast/skipping.glsl"
#endif

void main() {
    loadTransferFunction();
    Ray r;
    vec3 colour = vec3(0.0);
    float alpha = 0.0;
    int taken = 0, leaps = 0;
    int first = 0, k = -1, lookAgain = 0;
    if (setUpRay(r)) {
        k = r.n - 1;
        lookAgain = k;
#ifdef EMPTY_SPACE_SKIPPING
        if (!clipToOccupied(r, first, k)) k = -1;
#endif
    }
    // every iteration takes a sample or leaps, and both move k towards the eye: at most n iterations
    for (int i = 0; i < r.n && k >= first; i++) {
        vec3 p = samplePoint(r, k);
#ifdef EMPTY_SPACE_SKIPPING
        if (k <= lookAgain) { // the occupancy is looked up once per block the ray enters
            ivec2 go = leap(r, k, p, -1);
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
        colour = (1.0 - a) * colour + a * s.rgb;
        alpha = (1.0 - a) * alpha + a;
        taken++;
        k--;
    }
    writePixel(colour, alpha, taken, leaps);
}
