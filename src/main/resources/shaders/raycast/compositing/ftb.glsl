// Front-to-back (docs/rendering.md section 5): the samples' corrected opacities from the eye outwards, stopping early.
#include "raycast/compositing/emission.glsl"
#include "raycast/compositing/front.glsl"

const int walkStep = 1;

void addSample(inout Composite c, Ray r, int k, vec3 p) {
#ifdef PREINTEGRATED
    vec4 s = classifyPiece(c.carried, r, k, p, walkStep); // premultiplied
    float w = 1.0 - c.alpha;
    c.colour += w * s.rgb;
    c.alpha += w * s.a;
    bool last = k == r.n - 1;
    c.last = last ? s : c.last;
    c.weight = last ? w : c.weight;
#else
    vec4 s = classify(p, r.direction);
    under(c.colour, c.alpha, s.rgb, correctOpacity(s.a, r.exponent));
#endif
}

bool compositeDone(Composite c) { return terminates(c.alpha); }
