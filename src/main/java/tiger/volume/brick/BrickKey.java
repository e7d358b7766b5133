package tiger.volume.brick;

/**
 * One brick of a bricked volume: its level and its index along each axis of that level's brick grid.
 *
 * @param level the resolution level, 0 the finest
 * @param x the brick's index along x
 * @param y the brick's index along y
 * @param z the brick's index along z
 */
public record BrickKey(int level, int x, int y, int z) {}
