// What the emission-absorption schemes share (docs/rendering.md section 5): classified samples, and the premultiplied
// colour and opacity of the ray so far, which is the pixel.
#include "raycast/classification.glsl"

struct Composite {
    vec3 colour; // premultiplied C
    float alpha; // A
#ifdef PREINTEGRATED
    Endpoint carried; // the end of the last piece, which the next one shares
    vec4 last;        // the ray's last piece, n - 1, as composited at the table's Delta (0 until then)
    float weight;     // how much of it reaches the pixel
#endif
};

Composite initComposite() {
    loadTransferFunction();
#ifdef PREINTEGRATED
    return Composite(vec3(0.0), 0.0, noEndpoint(), vec4(0.0), 0.0);
#else
    return Composite(vec3(0.0), 0.0);
#endif
}

vec4 finishComposite(Composite c, Ray r) {
#ifdef PREINTEGRATED
    vec4 shorter = shortenLastPiece(c.last, c.weight, r);
    return vec4(c.colour + shorter.rgb, c.alpha + shorter.a);
#else
    return vec4(c.colour, c.alpha);
#endif
}
