// Includes a piece whose line 4 fails to compile.
#include "test/broken_piece.glsl"
out vec4 fragColour;

void main() {
    fragColour = vec4(brokenPiece(1.0));
}
