// Ray set-up of RENDER_CONTRACT section 4. Sample positions are the volume's texture coordinates p in [0,1]^3;
// lengths are in world units in the box's frame, x = (2p - 1) * halfSize.
#ifdef JITTER
#include "common/hash.glsl"
uniform uint jitterSeed;
#endif

uniform highp sampler2D exitPoints;
// The camera's rays in the box's frame, affine in the pixel's NDC (x, y) exactly as tiger.core.Camera.ray:
// origin = rayOrigin[0] + x rayOrigin[1] + y rayOrigin[2], direction likewise (then normalized).
uniform vec3 rayOrigin[3];
uniform vec3 rayDirection[3];
uniform vec3 halfSize;        // h
uniform vec2 viewportSize;    // W, H in pixels
uniform float sampleSpacing;  // requested spacing, s * delta
uniform float referenceStep;  // delta
uniform int maxSamples;       // bound on any ray's sample count (the box diagonal over the spacing)
uniform float grazingLength;  // segments this short only graze the box and show the background

struct Ray {
    vec3 start;      // texture coordinate where sampling starts (entry point, or the eye when inside)
    vec3 end;        // texture coordinate where the ray leaves the box
    int n;           // number of equal pieces
    float exponent;  // Delta' / delta, for opacity correction
    float offset;    // j: 0.5 (midpoint rule) or the pixel's jitter
    vec3 direction;  // unit direction in the box's frame (world lengths)
};

// Whether the rasterized box covers this pixel or one of its eight neighbours. The rasterizer snaps vertices to
// a sub-pixel grid, so on the silhouette it may disagree with the exact ray by a fraction of a pixel; the
// neighbourhood makes sure no pixel the exact ray hits is passed over.
bool nearBox(ivec2 pixel) {
    ivec2 last = ivec2(viewportSize) - 1;
    for (int dy = -1; dy <= 1; dy++) {
        for (int dx = -1; dx <= 1; dx++) {
            ivec2 q = clamp(pixel + ivec2(dx, dy), ivec2(0), last);
            if (texelFetch(exitPoints, q, 0).a > 0.0) return true;
        }
    }
    return false;
}

// Fills r for this pixel; false when the ray misses or only grazes the box (the pixel shows the background).
// The entry and exit passes say where the box is; the segment itself comes from the slab test on the exact ray,
// as the reference computes it, so that both agree about every pixel on the silhouette.
bool setUpRay(out Ray r) {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    r.start = vec3(0.0);
    r.end = vec3(0.0);
    r.n = 0;
    r.exponent = 1.0;
    r.offset = 0.5;
    r.direction = vec3(0.0, 0.0, -1.0);
    if (!nearBox(pixel)) return false;
    // perspective rays start at the eye, orthographic ones on the plane through it
    vec2 ndc = gl_FragCoord.xy / viewportSize * 2.0 - 1.0;
    vec3 origin = rayOrigin[0] + ndc.x * rayOrigin[1] + ndc.y * rayOrigin[2];
    vec3 direction = normalize(rayDirection[0] + ndc.x * rayDirection[1] + ndc.y * rayDirection[2]);
    // Measure the ray from its point nearest the box's centre: t values near the eye's distance (about 3) carry
    // float errors of about 3e-7, which flip n = ceil(L / Delta) on one ray in a few thousand; near the centre
    // they are ten times smaller. The ray itself starts at the eye, t = -centre.
    r.direction = direction;
    float centre = -dot(origin, direction);
    origin += centre * direction;
    float tIn = -centre, tOut = 1e30;
    for (int axis = 0; axis < 3; axis++) {
        float o = origin[axis], d = direction[axis], h = halfSize[axis];
        if (d == 0.0) {
            if (o < -h || o > h) return false; // parallel to this slab and outside it
        } else {
            float t1 = (-h - o) / d, t2 = (h - o) / d;
            tIn = max(tIn, min(t1, t2));
            tOut = min(tOut, max(t1, t2));
        }
    }
    float len = tOut - tIn;
    if (!(len > grazingLength)) return false;
    r.start = (origin + tIn * direction) / (2.0 * halfSize) + 0.5;
    r.end = (origin + tOut * direction) / (2.0 * halfSize) + 0.5;
    r.n = clamp(int(ceil(len / sampleSpacing)), 1, maxSamples);
    r.exponent = len / float(r.n) / referenceStep;
#ifdef JITTER
    // the contract counts rows from the top; gl_FragCoord from the bottom
    uvec2 topDown = uvec2(uint(pixel.x), uint(int(viewportSize.y) - 1 - pixel.y));
    r.offset = jitterOffset(topDown, jitterSeed);
#endif
    return true;
}

// Sample k (0-based from the eye) of the ray.
vec3 samplePoint(Ray r, int k) {
    return mix(r.start, r.end, (float(k) + r.offset) / float(r.n));
}
