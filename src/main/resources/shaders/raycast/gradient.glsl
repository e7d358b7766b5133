// The gradient of docs/rendering.md section 2, for 2D transfer functions and shading.
#ifdef GRADIENT_PRECOMPUTED
// The CPU's central differences at voxel centres over gmax, signed, with a ghost layer around them
// (tiger.volume.GradientVolume); filtered, they are the definition's gradient at p over gmax, up to 16-bit
// quantization.
uniform highp sampler3D gradients;
uniform vec3 gradientScale;  // n / (n + 2): the volume's voxels inside the grid's
uniform vec3 gradientOffset; // 1 / (n + 2): past the ghost layer

// The gradient over gmax, in voxel-index units.
vec3 gradientOverMax(vec3 p) {
    return texture(gradients, p * gradientScale + gradientOffset).rgb;
}

vec3 gradientDirection(vec3 p) {
    return gradientOverMax(p);
}

float gradientMagnitude(vec3 p) {
    return length(gradientOverMax(p));
}
#else
// Central differences of the reconstructed value one voxel away along each axis, in voxel-index units.
uniform float inverseMaxGradient; // 1 / gmax, or 0 when gmax = 0

vec3 gradient(vec3 p) {
    vec3 d = 1.0 / volumeSize();
    return vec3(sampleValue(p + vec3(d.x, 0.0, 0.0)) - sampleValue(p - vec3(d.x, 0.0, 0.0)),
                sampleValue(p + vec3(0.0, d.y, 0.0)) - sampleValue(p - vec3(0.0, d.y, 0.0)),
                sampleValue(p + vec3(0.0, 0.0, d.z)) - sampleValue(p - vec3(0.0, 0.0, d.z))) * 0.5;
}

vec3 gradientDirection(vec3 p) {
    return gradient(p);
}

float gradientMagnitude(vec3 p) {
    return length(gradient(p)) * inverseMaxGradient;
}
#endif
