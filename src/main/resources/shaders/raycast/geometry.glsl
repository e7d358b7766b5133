// Opaque geometry the host drew with the frame's camera (docs/rendering.md section 8), one texel per pixel: its
// depth ends the ray, and its colour is the pixel's background. Window depth 1 is the cleared value: no geometry.
uniform sampler2D geometryColour;
uniform sampler2D geometryDepth;
// window depth z back to the distance from the eye along the view direction: (a, b, 1) a / (b - z) for a
// perspective, (a, b, 0) a + b z for an orthographic projection (OpaqueGeometry.depthMapping)
uniform vec3 geometryDepthMapping;

// The distance from the eye (or the orthographic rays' plane) along the view direction to the geometry at the
// pixel, or 1e30 where there is none.
float geometryDistance(ivec2 pixel) {
    float z = texelFetch(geometryDepth, pixel, 0).r;
    if (z >= 1.0) return 1e30;
    vec3 m = geometryDepthMapping;
    return m.z > 0.5 ? m.x / (m.y - z) : m.x + m.y * z;
}

// The pixel's background with its opacity: the geometry's colour, opaque, where it was drawn, else the scene's,
// which the composite's alpha leaves transparent.
vec4 geometryBackground(ivec2 pixel, vec3 background) {
    bool drawn = texelFetch(geometryDepth, pixel, 0).r < 1.0;
    return drawn ? vec4(texelFetch(geometryColour, pixel, 0).rgb, 1.0) : vec4(background, 0.0);
}
