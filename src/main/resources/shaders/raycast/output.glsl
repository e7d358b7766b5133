// The ray caster's outputs: the composite over the background with its opacity as alpha, and the ray's sample count and empty-space
// leaps for the frame's account (read back only when asked for).
uniform vec3 background;
layout(location = 0) out vec4 fragColour;
layout(location = 1) out vec4 fragStats;

void writePixel(vec3 colour, float alpha, int samples, int leaps) {
    fragColour = vec4(colour + (1.0 - alpha) * background, alpha);
    fragStats = vec4(float(samples), float(leaps), 0.0, 1.0);
}

// A projection's value m shown as the contract says: grey with A = 1 without a TF, TF(m) uncorrected with one.
void writeProjection(float m, bool hit, int samples) {
    if (!hit) {
        writePixel(vec3(0.0), 0.0, samples, 0);
        return;
    }
#ifdef TF_1D
    vec4 c = texture(transferFunction, vec2(m, 0.5));
    writePixel(c.rgb * c.a, c.a, samples, 0);
#else
    writePixel(vec3(m), 1.0, samples, 0);
#endif
}
