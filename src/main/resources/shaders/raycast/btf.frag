// Back-to-front compositing (RENDER_CONTRACT section 5): from the exit point towards the eye, "over" each step.
#include "raycast/ray.glsl"
#include "raycast/sample.glsl"
#include "raycast/classification.glsl"
#include "raycast/output.glsl"

void main() {
    Ray r;
    vec3 colour = vec3(0.0);
    float alpha = 0.0;
    bool hit = setUpRay(r);
    for (int k = r.n - 1; hit && k >= 0; k--) {
        vec3 p = samplePoint(r, k);
        vec4 s = classify(p, sampleValue(p));
        float a = correctOpacity(s.a, r.exponent);
        colour = (1.0 - a) * colour + a * s.rgb;
        alpha = (1.0 - a) * alpha + a;
    }
    writePixel(colour, alpha, r.n);
}
