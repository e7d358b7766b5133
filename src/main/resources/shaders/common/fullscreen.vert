// A full-screen triangle: clip-space position in, its 0..1 viewport coordinate out.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 texCoord;
out vec2 screenCoord;

void main() {
    screenCoord = texCoord.xy;
    gl_Position = vec4(position, 1.0);
}
