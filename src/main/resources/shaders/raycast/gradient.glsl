// The gradient of RENDER_CONTRACT section 2, for 2D transfer functions and shading.
#ifdef GRADIENT_PRECOMPUTED
// The CPU's central differences at voxel centres, interpolated: unit direction in rgb (mapped to [0, 1]),
// magnitude over gmax in alpha.
uniform highp sampler3D gradients;

// A vector along the gradient (its length is not |g|), in voxel-index units.
vec3 gradientDirection(vec3 p) {
    return texture(gradients, p).rgb * 2.0 - 1.0;
}

float gradientMagnitude(vec3 p) {
    return texture(gradients, p).a;
}
#else
// Central differences of the reconstructed value one voxel away along each axis, in voxel-index units.
uniform float inverseMaxGradient; // 1 / gmax, or 0 when gmax = 0

vec3 gradient(vec3 p) {
    vec3 d = 1.0 / vec3(textureSize(volume, 0));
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
