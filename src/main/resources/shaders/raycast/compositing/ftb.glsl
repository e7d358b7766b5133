// Front-to-back (RENDER_CONTRACT section 5): from the eye outwards, stopping once the accumulated opacity reaches the
// threshold (the thesis tested the sample's opacity instead, which never stops on faint material).
#include "raycast/compositing/emission.glsl"

uniform float ertThreshold;

const int walkStep = 1;

void addSample(inout Composite c, Ray r, int k, vec3 p) {
    vec4 s = classify(p, r.direction);
    float a = correctOpacity(s.a, r.exponent);
    c.colour += (1.0 - c.alpha) * a * s.rgb;
    c.alpha += (1.0 - c.alpha) * a;
}

bool compositeDone(Composite c) {
#ifdef EARLY_TERMINATION
    return c.alpha >= ertThreshold;
#else
    return false;
#endif
}
