// What the front-to-back schemes share: "under" compositing from the eye outwards, and early termination once the
// accumulated opacity reaches the threshold (the thesis tested the sample's opacity, which never stops on faint
// material).
uniform float ertThreshold;

// C <- C + (1 - A) a c, A <- A + (1 - A) a for straight colour c and opacity a.
void under(inout vec3 colour, inout float alpha, vec3 c, float a) {
    colour += (1.0 - alpha) * a * c;
    alpha += (1.0 - alpha) * a;
}

bool terminates(float alpha) {
#ifdef EARLY_TERMINATION
    return alpha >= ertThreshold;
#else
    return false;
#endif
}
