/**
 * Vectors, matrices, rays, the orbit camera and colour values: plain values with no GL, shared by the GL toolkit
 * ({@code tiger.core}), the transfer-function model, the CPU reference and the renderers.
 */
package tiger.math;
