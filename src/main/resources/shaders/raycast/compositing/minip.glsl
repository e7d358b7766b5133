// Minimum intensity projection: the smallest normalized value along the ray.
#include "raycast/compositing/projection.glsl"

Composite initComposite() { return Composite(1.0); }

void addSample(inout Composite c, Ray r, int k, vec3 p) { c.m = min(c.m, sampleValue(p)); }

bool compositeDone(Composite c) { return mayExitEarly && c.m <= valueBounds.x; } // no later sample can change m

vec4 finishComposite(Composite c, Ray r) { return projected(c.m, r); }

#ifdef PROJECTION_LEAPS
// A block leapt over has no sample below its lowest value, and that is at least m (the bound is its negation): each
// skipped min(m, v) would have returned m itself, so the image is the one without leaps, bit for bit.
float leapBound(Composite c) { return -c.m; }
#endif
