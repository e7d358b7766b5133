// A piece with an error on its line 4 (an undeclared name).
float brokenPiece(float x) {
    float y = x * 2.0;
    return y + undeclaredName;
}
