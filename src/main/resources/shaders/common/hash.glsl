// Per-pixel jitter offset of docs/rendering.md section 4, bit for bit tiger.render.JitterHash.
// GLSL ES 3.00 / GLSL 3.30; the includer prepends #version.

uint pcgHash(uint v) {
    uint s = v * 747796405u + 2891336453u;
    uint w = ((s >> ((s >> 28u) + 4u)) ^ s) * 277803737u;
    return (w >> 22u) ^ w;
}

// j in [0, 1) for pixel (x, y) with y = 0 at the TOP row of the image (flip gl_FragCoord.y before calling).
float jitterOffset(uvec2 pixel, uint seed) {
    return float(pcgHash(pixel.x + pixel.y * 65536u + seed * 2654435769u) >> 8u) / 16777216.0;
}
