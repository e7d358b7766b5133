// Shows a rendered frame on screen, scaled to fit and centred (a frame of the window's size maps pixel for pixel),
// upside down: GLJPanel shows the rows as GL wrote them, bottom first at the top (see SwingGLView).
uniform highp sampler2D image;
uniform vec2 viewportSize;
uniform vec2 frameSize;
out vec4 fragColour;

void main() {
    float scale = min(viewportSize.x / frameSize.x, viewportSize.y / frameSize.y);
    vec2 shown = frameSize * scale;
    vec2 uv = (vec2(gl_FragCoord.x, viewportSize.y - gl_FragCoord.y) - 0.5 * (viewportSize - shown)) / shown;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) {
        fragColour = vec4(0.1, 0.1, 0.1, 1.0);
    } else {
        fragColour = vec4(texture(image, uv).rgb, 1.0);
    }
}
