// Transfer-function lookup of docs/rendering.md section 3 (straight colour, the opacity of one reference step),
// and the optional shading of tiger.render.Shading.
uniform highp sampler2D transferFunction;

#if defined(TF_2D) || defined(SHADING)
#include "raycast/gradient.glsl"
#endif

#ifdef SHADING
uniform vec4 shading;     // ambient, diffuse, specular, shininess
uniform vec3 voxelSize;   // size of a voxel along each axis of the box's frame
#ifdef ORIENTED
uniform vec3 normalToWorld[3]; // the columns of G^(-T): the world normal J^(-T) g is G^(-T) (g / voxelSize)
#endif

// Blinn-Phong with a headlight, two-sided; a sample with no gradient keeps its colour. towardsEye is in the box's
// frame: the dot product of the world normal with the world direction is that of n with it, only |N| needs G.
vec3 shade(vec3 p, vec3 colour, vec3 towardsEye) {
    vec3 n = gradientDirection(p) / voxelSize;
#ifdef ORIENTED
    float len = length(n.x * normalToWorld[0] + n.y * normalToWorld[1] + n.z * normalToWorld[2]);
#else
    float len = length(n);
#endif
    if (len == 0.0) return colour;
    float d = abs(dot(n, towardsEye)) / len;
    return clamp(colour * (shading.x + shading.y * d) + shading.z * pow(d, shading.w), 0.0, 1.0);
}
#endif

#ifdef TF_PIECES
// The 1D TF as linear pieces (tiger.tf.PiecewiseLinearLookup): a few multiply-adds instead of a texture fetch,
// which cost a quarter of a dense frame on llvmpipe. Unused pieces have scale, offset and rise 0.
uniform vec4 tfStart;
uniform vec2 tfRamp[TF_PIECES]; // piece i's share of its rise: clamp(v * x - y, 0, 1)
uniform vec4 tfRise[TF_PIECES];
// llvmpipe reads a uniform array's element afresh at every use in the ray loop (which made a dense frame 1.7 times
// slower); these copies are read once per ray
vec2 ramp[TF_PIECES];
vec4 rise[TF_PIECES];

void loadTransferFunction() {
    for (int i = 0; i < TF_PIECES; i++) {
        ramp[i] = tfRamp[i];
        rise[i] = tfRise[i];
    }
}

vec4 lookup1D(float v) {
    vec4 c = tfStart;
    for (int i = 0; i < TF_PIECES; i++) c += clamp(v * ramp[i].x - ramp[i].y, 0.0, 1.0) * rise[i];
    return c;
}
#else
void loadTransferFunction() { }

vec4 lookup1D(float v) { return texture(transferFunction, vec2(v, 0.5)); }
#endif

// The sample's colour and opacity at p for a ray running along direction.
vec4 classify(vec3 p, vec3 direction) {
    float v = sampleValue(p);
#ifdef TF_2D
    vec4 c = texture(transferFunction, vec2(v, gradientMagnitude(p)));
#else
    vec4 c = lookup1D(v);
#endif
#ifdef SHADING
    c.rgb = shade(p, c.rgb, -direction);
#endif
    return c;
}

// Opacity of a step of Delta' instead of delta: 1 - (1 - alpha)^(Delta'/delta). Clear and opaque samples are
// answered without pow, exactly 0 and 1: pow is the costliest instruction of the loop on llvmpipe, and clear
// samples are most samples of a dense scene that empty-space skipping leaves to the loop (halves its frame time).
float correctOpacity(float alpha, float exponent) {
    if (alpha <= 0.0) return 0.0;
    if (alpha >= 1.0) return 1.0;
    return 1.0 - pow(1.0 - alpha, exponent);
}
#ifdef PREINTEGRATED
#include "raycast/classification/preintegrated.glsl"
#endif
