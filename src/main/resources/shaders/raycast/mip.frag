// Maximum intensity projection: the largest normalized value along the ray.
#include "raycast/ray.glsl"
#include "raycast/sample.glsl"
uniform highp sampler2D transferFunction;
#include "raycast/output.glsl"

void main() {
    Ray r;
    bool hit = setUpRay(r);
    float m = 0.0;
    for (int k = 0; k < r.n; k++) {
        float v = sampleValue(samplePoint(r, k));
        m = max(m, v);
    }
    writeProjection(m, hit, r.n);
}
