// The normalized value at a texture coordinate: trilinear reconstruction (GL_LINEAR, clamp to edge), then
// the contract's normalization; from one 3D texture, or with BRICKED from the bricks of tiger.render.BrickedVolume.
#include "common/normalize.glsl"

#ifdef BRICKED
#include "raycast/bricked.glsl"
#else
uniform highp sampler3D volume;

float sampleValue(vec3 p) {
    return normalizedValue(texture(volume, p).r);
}

// The grid's size in voxels along each axis.
vec3 volumeSize() {
    return vec3(textureSize(volume, 0));
}
#endif
