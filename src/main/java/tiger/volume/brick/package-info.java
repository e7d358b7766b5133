/**
 * Bricked, multi-resolution volumes: the sources bricks are read from (a volume in memory, a chunked OME-Zarr
 * store, a memory-mapped raw file), their layout and the host cache that streams them. GL-free; the GPU side is in
 * {@code tiger.render}.
 */
package tiger.volume.brick;
