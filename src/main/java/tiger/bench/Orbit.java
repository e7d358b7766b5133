package tiger.bench;

import java.util.ArrayList;
import java.util.List;
import tiger.math.Camera;

/**
 * The camera positions a measurement visits. Frame time depends on the view (how far rays run through the
 * volume, how they walk the texture), so every arm of a comparison visits the same positions and a result holds
 * for views all round the volume rather than for one.
 */
public record Orbit(List<Camera> cameras) {
    public Orbit {
        if (cameras.isEmpty()) throw new IllegalArgumentException("an orbit needs at least one camera");
        cameras = List.copyOf(cameras);
    }

    /**
     * {@code n} azimuths evenly spaced round the full circle from the contract's default azimuth, at its default
     * elevation and distance (a = 30 + k·360/n, b = 20, d = 3).
     */
    public static Orbit ring(int n) {
        if (n <= 0) throw new IllegalArgumentException("an orbit needs at least one position, got " + n);
        List<Camera> cameras = new ArrayList<>(n);
        for (int k = 0; k < n; k++) {
            cameras.add(Camera.defaults()
                    .withOrbit(
                            Camera.DEFAULT_AZIMUTH + k * 360.0 / n, Camera.DEFAULT_ELEVATION, Camera.DEFAULT_DISTANCE));
        }
        return new Orbit(cameras);
    }

    public int size() {
        return cameras.size();
    }

    public Camera camera(int position) {
        return cameras.get(position);
    }
}
