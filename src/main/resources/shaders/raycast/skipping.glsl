// Empty-space skipping over the occupancy grid (tiger.render.Occupancy): one texel a block, its clearance: 0 where the
// block can contribute, else c/255, where no block within chessboard distance c - 1 of it can, so that a ray leaves
// that whole cube of empty blocks in one leap (one loop iteration, where it took one a block). Samples keep the
// positions the ray had without skipping (the same n, Delta' and offset); only the samples inside empty blocks are
// not taken, and those would have added exactly nothing.
// With PROJECTION_LEAPS (MIP, MinIP) the texel is the block's bound (tiger.render.ProjectionLeapBounds), and the
// block matters while its bound exceeds the ray's value so far (the scheme's leapBound).
uniform highp sampler3D occupancy;
uniform vec3 blocksPerUnit;   // blocks per unit of texture coordinate along each axis: n / the block edge
uniform vec3 occupiedMin;     // texture-coordinate box of the occupied blocks
uniform vec3 occupiedMax;

// Narrows the ray's sample indices to those that can lie in the occupied box (one more at each end, to be
// safe from rounding); false when the ray misses that box, which costs this one test.
bool clipToOccupied(Ray r, out int first, out int last) {
    vec3 d = r.end - r.start;
    float u0 = 0.0, u1 = 1.0;
    first = 0;
    last = -1;
    for (int axis = 0; axis < 3; axis++) {
        if (d[axis] == 0.0) {
            if (r.start[axis] < occupiedMin[axis] || r.start[axis] > occupiedMax[axis]) return false;
        } else {
            float t1 = (occupiedMin[axis] - r.start[axis]) / d[axis], t2 = (occupiedMax[axis] - r.start[axis]) / d[axis];
            u0 = max(u0, min(t1, t2));
            u1 = min(u1, max(t1, t2));
        }
    }
    if (u0 > u1) return false;
    first = max(0, int(floor(u0 * float(r.n) - r.offset)));
    last = min(r.n - 1, int(ceil(u1 * float(r.n) - r.offset)));
    return first <= last;
}

// The block holding texture coordinate p, clamped to the grid.
ivec3 blockOf(vec3 p) {
    return clamp(ivec3(floor(p * blocksPerUnit)), ivec3(0), textureSize(occupancy, 0) - 1);
}

// Where the walk goes from sample k at p, forwards (step 1) or backwards (step -1): x is the next sample to take
// (k itself when its block is occupied), y the first sample past k's block, or past the cube of empty blocks around
// it, in that direction, where the walk must look again. Samples between k and y lie in that block or cube up to
// rounding, which the blocks' margin of half a voxel covers (tiger.render.BlockGrid).
#ifdef PROJECTION_LEAPS
ivec2 leap(Ray r, int k, vec3 p, int step, float soFar) {
#else
ivec2 leap(Ray r, int k, vec3 p, int step) {
#endif
    ivec3 b = blockOf(p);
#ifdef PROJECTION_LEAPS
    bool occupied = texelFetch(occupancy, b, 0).r > soFar;
    int reach = 0;
#else
    float clearance = texelFetch(occupancy, b, 0).r * 255.0;
    bool occupied = clearance < 0.5;
    int reach = occupied ? 0 : int(clearance + 0.5) - 1; // empty blocks beyond b on every side
#endif
    vec3 lo = vec3(b - reach) / blocksPerUnit, hi = vec3(b + reach + 1) / blocksPerUnit;
    vec3 d = (r.end - r.start) * float(step);
    float u = step > 0 ? 1e30 : -1e30;
    for (int axis = 0; axis < 3; axis++) {
        if (d[axis] != 0.0) {
            float bound = d[axis] > 0.0 ? hi[axis] : lo[axis]; // the face the walk leaves the block through
            float t = (bound - r.start[axis]) / (r.end[axis] - r.start[axis]);
            u = step > 0 ? min(u, t) : max(u, t);
        }
    }
    float at = u * float(r.n) - r.offset; // fractional sample index of the block's (or cube's) far face
    int past = step > 0 ? max(k + 1, int(ceil(at))) : min(k - 1, int(floor(at)));
    return ivec2(occupied ? k : past, past);
}

#ifdef PREINTEGRATED
// The leap of pre-integrated piece k (from sample k to k + 1), decided at the end the walk enters it by (k forwards,
// k + 1 backwards): the pieces with both ends in that end's empty block, or in the cube of empty blocks around it,
// add nothing: the piece lies in the cube, so every value between its ends is taken in one of the cube's blocks and
// lies in its range, and the occupancy was widened to the table nodes around those. The piece that leaves the block
// or cube is left out too when it goes from its last end there into an empty block across a face: the piece then lies
// in the two blocks. Otherwise it is taken. As leap: x the next piece to take,
// y the piece where the walk looks again.
ivec2 pieceLeap(Ray r, int k, int step) {
    int entry = step > 0 ? k : k + 1;
    vec3 p = samplePoint(r, entry);
    ivec2 go = leap(r, entry, p, step);
    int crossing = go.y - (step > 0 ? 1 : 0); // the piece from the last end in the block to the first past it
    if (go.x == entry) return ivec2(k, crossing + step);
    ivec3 from = blockOf(samplePoint(r, go.y - step)), to = blockOf(samplePoint(r, go.y));
    ivec3 apart = abs(to - from);
    if (apart.x + apart.y + apart.z <= 1 && texelFetch(occupancy, to, 0).r > 0.0) {
        return ivec2(crossing + step, crossing + step);
    }
    return ivec2(crossing, crossing + step);
}
#endif
