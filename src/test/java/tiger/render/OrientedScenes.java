package tiger.render;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import tiger.math.Camera;
import tiger.math.Vec3;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.io.Volumes;

/** The scenes of the orientation tests (docs/rendering.md section 7), shared by the CPU and the GPU tests. */
final class OrientedScenes {
    private OrientedScenes() {}

    /**
     * {@return the MNI avg152T1 template (VTKData, BSD-3-Clause) from ../shared/datasets, with its white R and L marks}
     * The calling test is skipped, naming the file, when it is absent.
     */
    static Volume avg152() throws VolumeException {
        Path file = Path.of(
                System.getProperty("tiger.shared", "../shared"), "datasets", "avg152T1", "avg152T1_RL_nifti.nii.gz");
        assumeTrue(Files.isRegularFile(file), "shared dataset missing: " + file.toAbsolutePath());
        return Volumes.read(file);
    }

    /**
     * The schemes the orientation touches, by name, at {@code size}²: shaded compositing (the normal {@code J^(−T)g})
     * with a world clip plane, a 2D TF (the gradient magnitude), MIP, and shaded isosurfaces, from a view that sees
     * all three axes foreshortened. No crop box: that is in texture coordinates, so it crops stored data, not anatomy.
     */
    static Map<String, RenderSettings> cases(int size) {
        Map<String, RenderSettings> cases = new LinkedHashMap<>();
        cases.put(
                "ftb shaded, clip plane",
                view(size)
                        .transferFunction1D(TestTransferFunctions.ramp1D())
                        .shading(Shading.DEFAULT)
                        .clipping(Clipping.NONE.withPlanes(List.of(new ClipPlane(new Vec3(0.3, 1, -0.2), 0.1))))
                        .build());
        cases.put(
                "btf 2D",
                view(size)
                        .mode(CompositingMode.BACK_TO_FRONT)
                        .transferFunction2D(TestTransferFunctions.boundaries2D())
                        .build());
        cases.put("mip", view(size).mode(CompositingMode.MIP).build());
        cases.put(
                "iso shaded",
                view(size)
                        .mode(CompositingMode.ISO)
                        .isoSurfaces(TestTransferFunctions.isoSurfaces())
                        .shading(Shading.DEFAULT)
                        .build());
        return cases;
    }

    private static RenderSettings.Builder view(int size) {
        return RenderSettings.builder(size, size).camera(Camera.defaults().withOrbit(35, 25, 2.6));
    }
}
