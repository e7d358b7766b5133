// The ray caster of docs/rendering.md sections 4-5: one walk over a ray's samples for every scheme. The scheme's file
// (raycast/compositing/<scheme>.glsl, which COMPOSITING names) says which way the walk goes (walkStep) and how the
// samples combine: initComposite, addSample, compositeDone (its early exit) and finishComposite.
#include "raycast/ray.glsl"
#include "raycast/sample.glsl"
#include "raycast/output.glsl"
#ifdef EMPTY_SPACE_SKIPPING
#include "raycast/skipping.glsl"
#endif
#include COMPOSITING

void main() {
    Ray r;
    int first = 0, last = -1, taken = 0, leaps = 0;
    if (setUpRay(r)) {
        last = r.n - 1;
#ifdef EMPTY_SPACE_SKIPPING
        if (!clipToOccupied(r, first, last)) last = -1;
#endif
    }
    Composite c = initComposite();
    int k = walkStep > 0 ? first : last;
    int lookAgain = k;
    // every iteration takes a sample or leaps, and both move k by walkStep: at most n iterations
    for (int i = 0; i < r.n && (walkStep > 0 ? k <= last : k >= first); i++) {
        vec3 p = samplePoint(r, k);
#ifdef EMPTY_SPACE_SKIPPING
        if (walkStep > 0 ? k >= lookAgain : k <= lookAgain) { // the occupancy is looked up once per block the ray enters
#if defined(PREINTEGRATED)
            ivec2 go = pieceLeap(r, k, walkStep);
#elif defined(PROJECTION_LEAPS)
            ivec2 go = leap(r, k, p, walkStep, leapBound(c)); // the projection's value so far decides
#else
            ivec2 go = leap(r, k, p, walkStep);
#endif
            lookAgain = go.y;
            if (go.x != k) {
                k = go.x;
                leaps++;
                continue;
            }
        }
#endif
        addSample(c, r, k, p);
        taken++;
        k += walkStep;
        if (compositeDone(c)) break;
    }
    vec4 result = finishComposite(c, r);
    writePixel(result.rgb, result.a, taken, leaps);
}
