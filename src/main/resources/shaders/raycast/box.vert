// The volume's box: world position through model, view and projection; texture coordinates passed on.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 texCoord;
uniform mat4 modelViewProjection;
out vec3 boxCoord;

void main() {
    boxCoord = texCoord;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
