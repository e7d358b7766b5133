// Pre-integrated classification (tiger.render.PreIntegrationTable): piece k of the ray runs from sample k to sample
// k + 1, which sit at the pieces' ends (Ray.offset 0), and its colour and opacity come from the table at the two
// values. The pieces are of the table's Delta but the ray's last (Ray.lastRatio), so the table's premultiplied colour
// and opacity are composited as fetched, with no division and no pow in the loop; finishComposite shortens the last
// piece once a ray (a pow behind an if for that piece alone still cost every piece on llvmpipe, which runs an if's
// body whenever one of its SIMD lanes needs it).
uniform highp sampler2D preIntegrated; // (v_front across, v_back up) -> premultiplied colour and opacity
uniform vec2 preIntegratedNodes;       // v to the table's coordinate: (size - 1) / size and 0.5 / size

// The value at the end the last piece shared with the next, so that a piece fetches one new value where the walk did
// not leap to it.
struct Endpoint {
    int index;
    float value;
};

Endpoint noEndpoint() { return Endpoint(-1, 0.0); }

// Piece k's premultiplied colour and opacity for a piece of the table's Delta, p being sample k; carried is the end
// the walk came through, which walks forwards (step 1) or backwards (step -1, a constant: one branch is compiled).
// The end it enters by is fetched again only after a leap or at the walk's start.
vec4 classifyPiece(inout Endpoint carried, Ray r, int k, vec3 p, int step) {
    float front, back;
    if (step > 0) {
        if (carried.index != k) carried.value = sampleValue(p);
        front = carried.value;
        back = sampleValue(samplePoint(r, k + 1));
        carried = Endpoint(k + 1, back);
    } else {
        if (carried.index != k + 1) carried.value = sampleValue(samplePoint(r, k + 1));
        back = carried.value;
        front = sampleValue(p);
        carried = Endpoint(k, front);
    }
    return textureLod(preIntegrated, vec2(front, back) * preIntegratedNodes.x + preIntegratedNodes.y, 0.0);
}

// The ray's last piece shortened to its length: it keeps the table's colour C/A and takes the opacity
// 1 - (1 - A)^lastRatio; weight is how much of the piece reached the pixel. What to add to the pixel.
vec4 shortenLastPiece(vec4 last, float weight, Ray r) {
    if (!(last.a > 0.0) || r.lastRatio == 1.0) return vec4(0.0);
    return last * (weight * (correctOpacity(last.a, r.lastRatio) / last.a - 1.0));
}
