// One slice of a volume as stored: output pixel (column c, row r from the top) shows voxel (c, r, index) for
// axis z, (c, index, r) for y and (index, c, r) for x. The grey level is the contract's normalized value.
#include "common/normalize.glsl"

uniform highp sampler3D volume;
uniform int axis;        // 0 = x, 1 = y, 2 = z
uniform float slice;     // texture coordinate of the slice along the axis
out vec4 fragColour;

void main() {
    vec2 size = vec2(textureSize(volume, 0)[axis == 0 ? 1 : 0], textureSize(volume, 0)[axis == 2 ? 1 : 2]);
    // gl_FragCoord counts rows from the bottom; the contract's images count them from the top
    vec2 uv = vec2(gl_FragCoord.x, size.y - gl_FragCoord.y) / size;
    vec3 p = axis == 2 ? vec3(uv, slice) : (axis == 1 ? vec3(uv.x, slice, uv.y) : vec3(slice, uv));
    float v = normalizedValue(texture(volume, p).r);
    fragColour = vec4(v, v, v, 1.0);
}
