out vec4 fragColour;

void main() {
    fragColour = vec4(1.0) // line 4: missing semicolon
}
