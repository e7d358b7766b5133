// Average intensity projection: the true mean of the samples (the thesis's pseudocode repeated MIP's max).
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
        m = m + v;
    }
    writeProjection(m / float(max(r.n, 1)), hit, r.n);
}
