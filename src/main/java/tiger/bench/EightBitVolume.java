package tiger.bench;

import java.nio.ByteBuffer;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * What an 8-bit texture of a 16-bit or float volume holds: its physical values quantized to 256 levels over the
 * volume's own range, with the rescale that maps them back and the same affine, so that the same value range, TFs,
 * placement and reference apply and the difference in the picture is the quantization's alone.
 */
final class EightBitVolume {
    private EightBitVolume() {}

    /**
     * {@code volume} as uint8: stored {@code s = round(255·(r − min)/(max − min))} and physical
     * {@code min + s·(max − min)/255}.
     */
    static Volume of(Volume volume) {
        double lo = volume.min(), width = volume.max() - volume.min();
        Volume.Builder builder = Volume.builder(volume.nx(), volume.ny(), volume.nz(), VoxelType.UINT8)
                .spacing(volume.sx(), volume.sy(), volume.sz())
                .rescale(width > 0 ? width / 255 : 1, lo);
        ByteBuffer out = builder.allocate();
        int chunk = volume.nx() * volume.ny();
        float[] stored = new float[chunk];
        for (long first = 0; first < volume.voxelCount(); first += chunk) {
            volume.storedValues(first, stored, chunk);
            for (int v = 0; v < chunk; v++) {
                double r = volume.slope() * stored[v] + volume.intercept();
                out.put((byte) (width > 0 ? Math.round(255 * (r - lo) / width) : 0));
            }
        }
        Volume eight = builder.build();
        // placed where the original is, or the study would compare two pictures of differently placed boxes
        return volume.affine().map(eight::withAffine).orElse(eight);
    }
}
