package tiger.bench;

import java.util.List;
import tiger.render.RenderSettings;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;

/**
 * A transfer function as the studies use it: a short id for files and columns, a title for tables and plots, the
 * function and its baked table (at {@link TransferFunction#DEFAULT_RESOLUTION}, as the viewer bakes it).
 */
public record BenchTransferFunction(String id, String title, TransferFunction function, TransferFunctionImage table) {

    public static BenchTransferFunction of(String id, String title, TransferFunction function) {
        return new BenchTransferFunction(id, title, function, function.bake(TransferFunction.DEFAULT_RESOLUTION));
    }

    /**
     * The thesis's four test TFs over normalized values (each volume's own range): three 1D ones that leave
     * different shares of the volume opaque, and one 2D one over gradient magnitude.
     */
    public static List<BenchTransferFunction> thesis() {
        return List.of(
                of("tf1", "TF 1 ramp to white", TransferFunctionPresets.darkRampToWhite()),
                of("tf2", "TF 2 narrow high band", TransferFunctionPresets.highBand()),
                of("tf3", "TF 3 middle band", TransferFunctionPresets.middleBand()),
                of("tf4", "TF 4 boundaries (2D)", TransferFunctionPresets.gradientBoundaries()));
    }

    public boolean twoD() {
        return function.usesGradient();
    }

    /** {@code builder} with this TF set as 1D or 2D, as the function needs. */
    public RenderSettings.Builder applyTo(RenderSettings.Builder builder) {
        return twoD() ? builder.transferFunction2D(table) : builder.transferFunction1D(table);
    }
}
