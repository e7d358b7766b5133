// The normalized value at a texture coordinate: trilinear reconstruction (GL_LINEAR, clamp to edge), then
// the contract's normalization.
#include "common/normalize.glsl"

uniform highp sampler3D volume;

float sampleValue(vec3 p) {
    return normalizedValue(texture(volume, p).r);
}
