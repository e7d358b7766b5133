// Shows a rendered frame on screen, pixel for pixel (the frame has the window's size).
uniform highp sampler2D image;
in vec2 screenCoord;
out vec4 fragColour;

void main() {
    fragColour = vec4(texelFetch(image, ivec2(gl_FragCoord.xy), 0).rgb, 1.0);
}
