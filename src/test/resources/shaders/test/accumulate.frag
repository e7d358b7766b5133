// One compositing step of a sample of opacity alpha and colour 1 onto the running opacity kept in a 1x1 target
// between passes: what an intermediate target's format does to accumulation (tiger.stress.OpacityExtremesGLTest).
uniform highp sampler2D previous;
uniform float alpha;
out vec4 fragColour;

void main() {
    float a = texelFetch(previous, ivec2(0), 0).a;
#ifdef BACK_TO_FRONT
    a = (1.0 - alpha) * a + alpha;
#else
    a = a + (1.0 - a) * alpha;
#endif
    fragColour = vec4(a);
}
