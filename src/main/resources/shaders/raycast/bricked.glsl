// Sampling through bricks (tiger.render.BrickedVolume, tiger.volume.brick.BrickLayout): level L's grid of size n is
// cut into bricks of P voxels an axis, each stored with a one-voxel apron in a slot of the atlas (P + 2 texels an
// axis); the page table maps a brick to its slot, or -1 while it is not resident. A read at voxel coordinate
// u = p n - 1/2 of brick b = floor((u + 1/2) / P) touches only its slot, so it equals the one-texture read there.
// A sample starts at the level its footprint picks (tiger.render.LevelOfDetail), at least finestLevel, and falls
// back to coarser levels where a brick is not resident.
#define MAX_LEVELS 16
uniform highp sampler3D brickAtlas;
uniform highp isampler3D pageTable;   // each level's table stacked along z, from its pageOffset: the slot's
                                      // position in the atlas as x | y << 10 | z << 20 (BrickAtlas.entry), or -1
uniform vec3 levelSize[MAX_LEVELS];   // each level's grid size n
uniform ivec3 levelBricks[MAX_LEVELS]; // each level's bricks along each axis
uniform int pageOffset[MAX_LEVELS];
uniform int finestLevel;
uniform int coarsestLevel;
uniform vec3 brickPayload;            // P along each axis
uniform vec3 slotSize;                // P + 2
uniform vec3 atlasSize;               // the atlas in texels
uniform float levelBias;              // added to log2(footprint / delta); -1e30 keeps finestLevel

// The level for a sample at p: a pixel's height at the sample's distance from the eye, from the rays of ray.glsl
// (half the view's height at the look-at distance is |rayOrigin[2]|, its growth per unit of distance
// |rayDirection[2]|), against the full grid's voxel.
int levelAt(vec3 p) {
    vec3 eye = rayOrigin[0] - eyeDistance * rayDirection[0];
    float r = length((2.0 * p - 1.0) * halfSize - eye);
    float footprint = 2.0 / viewportSize.y * (length(rayOrigin[2]) + (r - eyeDistance) * length(rayDirection[2]));
    float l = floor(log2(max(footprint, 1e-30) / referenceStep) + levelBias);
    return int(clamp(l, float(finestLevel), float(coarsestLevel)));
}

float sampleValue(vec3 p) {
    // one level resident (BrickedVolume.upload): no footprint to work out
    int first = finestLevel == coarsestLevel ? finestLevel : levelAt(p);
    for (int level = first; level <= coarsestLevel && level < MAX_LEVELS; level++) {
        vec3 n = levelSize[level];
        // clamped to the edge voxels' centres' half-voxel border: clamp to edge, and never past the apron
        vec3 u = clamp(p * n - 0.5, vec3(-0.5), n - 0.5);
        ivec3 b = clamp(ivec3(floor((u + 0.5) / brickPayload)), ivec3(0), levelBricks[level] - 1);
        int entry = texelFetch(pageTable, ivec3(b.xy, b.z + pageOffset[level]), 0).r;
        if (entry < 0) continue;
        ivec3 s = ivec3(entry & 1023, (entry >> 10) & 1023, entry >> 20); // shifts, no integer division a sample
        // texel t of the slot holds voxel b P - 1 + t; its centre is at t + 1/2
        vec3 t = u - (vec3(b) * brickPayload - 1.0);
        return normalizedValue(texture(brickAtlas, (vec3(s) * slotSize + t + 0.5) / atlasSize).r);
    }
    return 0.0; // not reached: the coarsest level is resident
}

vec3 volumeSize() {
    return levelSize[0];
}
