// Ray set-up of docs/rendering.md sections 4 and 8. Sample positions are the volume's texture coordinates p in [0,1]^3;
// the box's frame is b = (2p - 1) * halfSize, and lengths are in world units: the world itself unless ORIENTED.
#ifdef JITTER
#include "common/hash.glsl"
uniform uint jitterSeed;
#endif
#ifdef GEOMETRY
#include "raycast/geometry.glsl"
#endif

// The camera's rays in the box's frame, affine in the pixel's NDC (x, y), the rays of tiger.math.Camera.ray:
// the point where the ray crosses the plane through the look-at point is rayOrigin[0] + x rayOrigin[1] +
// y rayOrigin[2]; the direction is rayDirection[0] + x rayDirection[1] + y rayDirection[2], and the eye (or the
// orthographic ray's start) lies eyeDistance times that unnormalized direction behind the crossing.
uniform vec3 rayOrigin[3];
uniform vec3 rayDirection[3];
uniform float eyeDistance;
uniform vec3 halfSize;        // h
uniform vec2 viewportSize;    // W, H in pixels
uniform float sampleSpacing;  // requested spacing, s * delta
uniform float referenceStep;  // delta
uniform int maxSamples;       // bound on any ray's sample count, the reference's N_max (or the diagonal's)
uniform float grazingLength;  // segments this short only graze the box and show the background
uniform vec3 cropMin;         // the crop box in the box's frame, (2 c0 - 1) h to (2 c1 - 1) h: the box when not cropped
uniform vec3 cropMax;
#ifdef ORIENTED
// the columns of G, the linear map from the box's frame to the world (tiger.render.VolumeBox): a volume placed by its
// affine is a parallelepiped in the world, and a box in this frame
uniform vec3 boxToWorld[3];
#endif
#ifdef CLIP_PLANES
// Clipping.MAX_PLANES half-spaces n.x <= e of the box's frame as (n, e); unused ones are (0, 0, 0, 1)
uniform vec4 clipPlanes[CLIP_PLANES];
#endif

struct Ray {
    vec3 start;      // texture coordinate where sampling starts (entry point, or the eye when inside)
    vec3 end;        // texture coordinate where the ray leaves the box
    int n;           // number of equal pieces
    float exponent;  // Delta' / delta, for opacity correction
    float offset;    // j: 0.5 (midpoint rule), the pixel's jitter, or 0 (pre-integration's ends)
    vec3 direction;  // direction in the box's frame, of unit length in the world (t is in world units)
#ifdef PREINTEGRATED
    // Pre-integration's pieces are of the table's Delta but the last, which ends at the exit point: end lies past
    // it, where n whole pieces would end, and the exit point is sample endIndex, in (n - 1, n]; the last piece is
    // lastRatio = endIndex - (n - 1) of Delta.
    float endIndex;
    float lastRatio;
#endif
};

// Fills r for this pixel; false when the ray misses or only grazes what is kept of the box (the pixel shows the
// background). The segment comes from the slab test on the exact ray against the crop box, then from each clip
// plane's crossing, as the reference computes it.
bool setUpRay(out Ray r) {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    r.start = vec3(0.0);
    r.end = vec3(0.0);
    r.n = 0;
    r.exponent = 1.0;
#ifdef PREINTEGRATED
    r.offset = 0.0; // samples at the pieces' ends (raycast/classification/preintegrated.glsl)
    r.endIndex = 0.0;
    r.lastRatio = 1.0;
#else
    r.offset = 0.5;
#endif
    r.direction = vec3(0.0, 0.0, -1.0);
    vec2 ndc = gl_FragCoord.xy / viewportSize * 2.0 - 1.0;
    // The ray is measured from where it crosses the plane through the look-at point, near the box: t values there
    // are small and exact to float rounding however far the eye is. The ray starts at the eye, eyeDistance behind.
    vec3 origin = rayOrigin[0] + ndc.x * rayOrigin[1] + ndc.y * rayOrigin[2];
    vec3 along = rayDirection[0] + ndc.x * rayDirection[1] + ndc.y * rayDirection[2];
#ifdef ORIENTED
    float scale = length(along.x * boxToWorld[0] + along.y * boxToWorld[1] + along.z * boxToWorld[2]);
#else
    float scale = length(along);
#endif
    vec3 direction = along / scale;
    r.direction = direction;
    float tIn = -eyeDistance * scale, tOut = 1e30;
    for (int axis = 0; axis < 3; axis++) {
        float o = origin[axis], d = direction[axis], lo = cropMin[axis], hi = cropMax[axis];
        if (d == 0.0) {
            // parallel to this slab: outside it by more than rounding misses
            if (o < lo - grazingLength || o > hi + grazingLength) return false;
        } else {
            float t1 = (lo - o) / d, t2 = (hi - o) / d;
            tIn = max(tIn, min(t1, t2));
            tOut = min(tOut, max(t1, t2));
        }
    }
#ifdef CLIP_PLANES
    for (int i = 0; i < CLIP_PLANES; i++) {
        vec4 plane = clipPlanes[i];
        float along = dot(plane.xyz, direction), room = plane.w - dot(plane.xyz, origin);
        if (along == 0.0) {
            if (room < 0.0) return false; // parallel, on the side cut away
        } else if (along > 0.0) {
            tOut = min(tOut, room / along);
        } else {
            tIn = max(tIn, room / along);
        }
    }
#endif
#ifdef GEOMETRY
    // t counts from the look-at plane, eyeDistance from the eye along the view direction, and one unit along the view
    // direction is scale along the ray
    tOut = min(tOut, (geometryDistance(pixel) - eyeDistance) * scale);
#endif
    float len = tOut - tIn;
    if (!(len > grazingLength)) return false;
    r.start = (origin + tIn * direction) / (2.0 * halfSize) + 0.5;
    r.end = (origin + tOut * direction) / (2.0 * halfSize) + 0.5;
    r.n = int(clamp(ceil(len / sampleSpacing), 1.0, float(maxSamples))); // clamped in float: no int overflow
    r.exponent = len / float(r.n) / referenceStep;
#ifdef PREINTEGRATED
    // n is never clamped here: tiger.render.PreIntegrationTable.requireFewEnoughPieces refuses such a step
    r.endIndex = len / sampleSpacing;
    r.end = mix(r.start, r.end, float(r.n) / r.endIndex);
    r.lastRatio = r.endIndex - float(r.n - 1);
#endif
#ifdef JITTER
    // the contract counts rows from the top; gl_FragCoord from the bottom
    uvec2 topDown = uvec2(uint(pixel.x), uint(int(viewportSize.y) - 1 - pixel.y));
    r.offset = jitterOffset(topDown, jitterSeed);
#endif
    return true;
}

// Sample k (0-based from the eye) of the ray.
vec3 samplePoint(Ray r, int k) {
#ifdef PREINTEGRATED
    return mix(r.start, r.end, min(float(k), r.endIndex) / float(r.n));
#else
    return mix(r.start, r.end, (float(k) + r.offset) / float(r.n));
#endif
}
