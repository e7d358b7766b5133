/**
 * Chunked, multi-resolution volume stores: Zarr v2 arrays and OME-Zarr {@code multiscales} pyramids, read from a
 * local folder ({@link tiger.volume.zarr.LocalStore}) or over HTTP(S) ({@link tiger.volume.zarr.HttpStore}) and
 * written by {@link tiger.volume.zarr.OmeZarrWriter}. Every store is untrusted input: metadata is validated before
 * anything is allocated from it, and every value read is bounded by what the validated metadata promises.
 */
package tiger.volume.zarr;
