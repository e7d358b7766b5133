// Average intensity projection: the true mean of the samples (the thesis's pseudocode repeated MIP's max); m holds
// their sum until the end.
#include "raycast/compositing/projection.glsl"

Composite initComposite() { return Composite(0.0); }

void addSample(inout Composite c, Ray r, int k, vec3 p) { c.m = c.m + sampleValue(p); }

bool compositeDone(Composite c) { return false; }

vec4 finishComposite(Composite c, Ray r) { return projected(c.m / float(max(r.n, 1)), r); }
