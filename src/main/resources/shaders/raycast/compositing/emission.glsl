// What the emission-absorption schemes share (docs/rendering.md section 5): classified samples, and the premultiplied
// colour and opacity of the ray so far, which is the pixel.
#include "raycast/classification.glsl"

struct Composite {
    vec3 colour; // premultiplied C
    float alpha; // A
#ifdef PREINTEGRATED
    Endpoint carried; // the end of the last piece, which the next one shares
#endif
};

Composite initComposite() {
    loadTransferFunction();
#ifdef PREINTEGRATED
    return Composite(vec3(0.0), 0.0, noEndpoint());
#else
    return Composite(vec3(0.0), 0.0);
#endif
}

vec4 finishComposite(Composite c, Ray r) { return vec4(c.colour, c.alpha); }
