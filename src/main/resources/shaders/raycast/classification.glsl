// Transfer-function lookup of RENDER_CONTRACT section 3: straight colour and the opacity of one reference step.
uniform highp sampler2D transferFunction;

#ifdef TF_2D
#include "raycast/gradient.glsl"

vec4 classify(vec3 p, float v) {
    return texture(transferFunction, vec2(v, gradientMagnitude(p)));
}
#else
vec4 classify(vec3 p, float v) {
    return texture(transferFunction, vec2(v, 0.5));
}
#endif

// Opacity of a step of Delta' instead of delta: 1 - (1 - alpha)^(Delta'/delta).
float correctOpacity(float alpha, float exponent) {
    return 1.0 - pow(max(1.0 - alpha, 0.0), exponent);
}
