// Contract section 2: a texture read t maps to the normalized value v = clamp(t * scale + offset, 0, 1);
// scale and offset carry the texel encoding, the file's rescale and the value range (see VolumeTexture).
uniform vec2 valueMapping; // (scale, offset)

float normalizedValue(float texel) {
    return clamp(texel * valueMapping.x + valueMapping.y, 0.0, 1.0);
}
