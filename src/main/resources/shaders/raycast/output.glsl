// The ray caster's outputs: the composite over the background with its opacity as alpha, and, with RAY_STATISTICS
// (only when someone reads them), the ray's sample count and empty-space leaps for the frame's account.
uniform vec3 background;
layout(location = 0) out vec4 fragColour;
#ifdef RAY_STATISTICS
layout(location = 1) out vec4 fragStats;
#endif

void writePixel(vec3 colour, float alpha, int samples, int leaps) {
#ifdef GEOMETRY
    vec4 b = geometryBackground(ivec2(gl_FragCoord.xy), background);
#else
    vec4 b = vec4(background, 0.0);
#endif
    fragColour = vec4(colour + (1.0 - alpha) * b.rgb, max(alpha, b.a)); // over opaque geometry the pixel is opaque
#ifdef RAY_STATISTICS
    fragStats = vec4(float(samples), float(leaps), 0.0, 1.0);
#endif
}
