// Enlarges a reduced-resolution composite to the display's size by bilinear interpolation between the four
// nearest source texel centres, fetched exactly (float targets are not filterable on every GLES 3.0 device).
uniform highp sampler2D image;
uniform vec2 sourceSize;
uniform vec2 targetSize;
out vec4 fragColour;

void main() {
    vec2 p = gl_FragCoord.xy * sourceSize / targetSize - 0.5; // in source texels, centres at integers
    ivec2 i = ivec2(floor(p));
    vec2 f = p - floor(p);
    ivec2 last = ivec2(sourceSize) - 1;
    vec3 a = texelFetch(image, clamp(i, ivec2(0), last), 0).rgb;
    vec3 b = texelFetch(image, clamp(i + ivec2(1, 0), ivec2(0), last), 0).rgb;
    vec3 c = texelFetch(image, clamp(i + ivec2(0, 1), ivec2(0), last), 0).rgb;
    vec3 d = texelFetch(image, clamp(i + ivec2(1, 1), ivec2(0), last), 0).rgb;
    fragColour = vec4(mix(mix(a, b, f.x), mix(c, d, f.x), f.y), 1.0);
}
