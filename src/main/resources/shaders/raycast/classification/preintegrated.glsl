// Pre-integrated classification (tiger.render.PreIntegrationTable): piece k of the ray runs from sample k to sample
// k + 1, which sit at the pieces' ends (Ray.offset 0), and its colour and opacity come from the table at the two
// values, integrated for a piece of Delta = s delta and scaled to the ray's Delta' as the table's class says.
uniform highp sampler2D preIntegrated; // (v_front across, v_back up) -> premultiplied colour and opacity
uniform float preIntegratedSize;       // nodes per axis, v = i / (size - 1)
uniform float preIntegratedStep;       // s: the table's Delta over delta

// The value at the end the last piece shared with the next: each piece fetches one new value, not two.
struct Endpoint {
    int index;
    float value;
};

Endpoint noEndpoint() { return Endpoint(-1, 0.0); }

// Piece k's colour (straight) and opacity for the ray, p being sample k; carried is the end the walk came through,
// which walks forwards (step 1) or backwards (step -1).
vec4 classifyPiece(inout Endpoint carried, Ray r, int k, vec3 p, int step) {
    float front = carried.index == k ? carried.value : sampleValue(p);
    float back = carried.index == k + 1 ? carried.value : sampleValue(samplePoint(r, k + 1));
    carried = step > 0 ? Endpoint(k + 1, back) : Endpoint(k, front);
    vec2 at = (vec2(front, back) * (preIntegratedSize - 1.0) + 0.5) / preIntegratedSize;
    vec4 t = texture(preIntegrated, at);
    if (t.a <= 0.0) return vec4(0.0);
    return vec4(t.rgb / t.a, correctOpacity(t.a, r.exponent / preIntegratedStep));
}
