// Back-to-front (docs/rendering.md section 5): from the exit point towards the eye, "over" each sample.
#include "raycast/compositing/emission.glsl"

const int walkStep = -1;

void addSample(inout Composite c, Ray r, int k, vec3 p) {
#ifdef PREINTEGRATED
    vec4 s = classifyPiece(c.carried, r, k, p, walkStep);
    float a = s.a;
#else
    vec4 s = classify(p, r.direction);
    float a = correctOpacity(s.a, r.exponent);
#endif
    c.colour = (1.0 - a) * c.colour + a * s.rgb;
    c.alpha = (1.0 - a) * c.alpha + a;
}

bool compositeDone(Composite c) { return false; }
