// Minimum intensity projection: the smallest normalized value along the ray.
#include "raycast/ray.glsl"
#include "raycast/sample.glsl"
uniform highp sampler2D transferFunction;
uniform float extremeValue; // the largest (MIP) or smallest (MinIP) normalized value in the volume
#include "raycast/output.glsl"

void main() {
    Ray r;
    bool hit = setUpRay(r);
    float m = 1.0;
    int k = 0;
    while (k < r.n) {
        float v = sampleValue(samplePoint(r, k));
        m = min(m, v);
        k++;
#ifdef PROJECTION_EARLY_EXIT
        if (m <= extremeValue) break; // no later sample can change m
#endif
    }
    writeProjection(m, hit, k);
}
