// Maximum intensity projection: the largest normalized value along the ray.
#include "raycast/compositing/projection.glsl"

Composite initComposite() { return Composite(0.0); }

void addSample(inout Composite c, Ray r, int k, vec3 p) { c.m = max(c.m, sampleValue(p)); }

bool compositeDone(Composite c) { return mayExitEarly && c.m >= valueBounds.y; } // no later sample can change m

vec4 finishComposite(Composite c, Ray r) { return projected(c.m, r); }

#ifdef PROJECTION_LEAPS
// A block leapt over has no sample above its bound, and the bound is at most m: each skipped max(m, v) would have
// returned m itself, so the image is the one without leaps, bit for bit. Leaps pay once the ray has met a large m.
float leapBound(Composite c) { return c.m; }
#endif
