// Entry (front faces) or exit (back faces) points: the box's texture coordinate, alpha 1 where the box is hit.
in vec3 boxCoord;
out vec4 fragColour;

void main() {
    fragColour = vec4(boxCoord, 1.0);
}
