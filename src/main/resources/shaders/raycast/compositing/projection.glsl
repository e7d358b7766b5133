// What the projections share: the walk from the eye, one value m per ray, shown as docs/rendering.md section 5 says,
// grey with A = 1 without a TF, TF(m) uncorrected with one; the background where the ray misses the box.
uniform highp sampler2D transferFunction;
uniform vec2 valueBounds; // the smallest and largest normalized value in the volume, for the early exits

#ifdef PROJECTION_EARLY_EXIT
const bool mayExitEarly = true;
#else
const bool mayExitEarly = false;
#endif

const int walkStep = 1;

struct Composite {
    float m;
};

vec4 projected(float m, Ray r) {
    if (r.n == 0) return vec4(0.0);
#ifdef TF_1D
    vec4 c = texture(transferFunction, vec2(m, 0.5));
    return vec4(c.rgb * c.a, c.a);
#else
    return vec4(vec3(m), 1.0);
#endif
}
