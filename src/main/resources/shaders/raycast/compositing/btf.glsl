// Back-to-front (docs/rendering.md section 5): from the exit point towards the eye, "over" each sample.
#include "raycast/compositing/emission.glsl"

const int walkStep = -1;

void addSample(inout Composite c, Ray r, int k, vec3 p) {
#ifdef PREINTEGRATED
    vec4 s = classifyPiece(c.carried, r, k, p, walkStep); // premultiplied
    float a = s.a;
    c.colour = (1.0 - a) * c.colour + s.rgb;
    // the last piece is the walk's first: what reaches the pixel of it is the transmittance of the pieces after it
    bool last = k == r.n - 1;
    c.last = last ? s : c.last;
    c.weight = last ? 1.0 : c.weight * (1.0 - a);
#else
    vec4 s = classify(p, r.direction);
    float a = correctOpacity(s.a, r.exponent);
    c.colour = (1.0 - a) * c.colour + a * s.rgb;
#endif
    c.alpha = (1.0 - a) * c.alpha + a;
}

bool compositeDone(Composite c) { return false; }
