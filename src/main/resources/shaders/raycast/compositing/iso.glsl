// Isosurfaces (docs/rendering.md section 5, iso): iso-value i is hit between samples k - 1 and k when the two lie on
// either side of it, at the fraction (tau_i - v_(k-1)) / (v_k - v_(k-1)) of the piece; hits are composited front to
// back in order of t (ties in order of i) with the surface's own opacity, shaded at the hit when shading is on.
// Empty-space leaps pass over blocks whose values exclude every iso-value (Occupancy.ofIsoValues): two such blocks
// that touch lie on the same side of each tau, so only the pairs at either end of a leap can hold hits, and
// addSample reads the samples there that the walk did not take.
#include "raycast/classification.glsl"
#include "raycast/compositing/front.glsl"

uniform vec4 isoValues;      // tau_i in normalized value units; unused ones are -1, which no value crosses
uniform vec4 isoColours[4];  // each surface's straight colour and its own opacity (IsoSurface.MAX_SURFACES)

const int walkStep = 1;

struct Composite {
    vec3 colour;    // premultiplied C
    float alpha;    // A
    float previous; // the value at sample last
    int last;       // the last sample whose value is known, -1 before the first
};

Composite initComposite() { return Composite(vec3(0.0), 0.0, 0.0, -1); }

bool compositeDone(Composite c) { return terminates(c.alpha); }

// The hits between samples k - 1 (value a) and k (value b).
void addHits(inout Composite c, Ray r, int k, float a, float b) {
    bvec4 crossed = notEqual(lessThan(vec4(a), isoValues), lessThan(vec4(b), isoValues));
    if (!any(crossed)) return;
    vec4 f = (isoValues - a) / (b - a);
    for (int n = 0; n < 4; n++) {
        int next = -1; // the nearest hit left, the lowest index among equals
        for (int i = 0; i < 4; i++) {
            if (crossed[i] && (next < 0 || f[i] < f[next])) next = i;
        }
        if (next < 0 || compositeDone(c)) return;
        crossed[next] = false;
        vec4 s = isoColours[next];
        vec3 colour = s.rgb;
#ifdef SHADING
        colour = shade(mix(r.start, r.end, (float(k - 1) + f[next] + r.offset) / float(r.n)), colour, -r.direction);
#endif
        under(c.colour, c.alpha, colour, s.a);
    }
}

void addSample(inout Composite c, Ray r, int k, vec3 p) {
    if (k > c.last + 1) { // samples before k were leapt over: the pair after the last one known, then the one before k
        if (c.last >= 0) addHits(c, r, c.last + 1, c.previous, sampleValue(samplePoint(r, c.last + 1)));
        c.previous = sampleValue(samplePoint(r, k - 1));
        c.last = k - 1;
    }
    float v = sampleValue(p);
    if (c.last >= 0) addHits(c, r, k, c.previous, v);
    c.previous = v;
    c.last = k;
}

vec4 finishComposite(Composite c, Ray r) {
    // the walk may have leapt over the ray's last samples: the pair after the last one known
    if (c.last >= 0 && c.last < r.n - 1 && !compositeDone(c)) {
        addHits(c, r, c.last + 1, c.previous, sampleValue(samplePoint(r, c.last + 1)));
    }
    return vec4(c.colour, c.alpha);
}
