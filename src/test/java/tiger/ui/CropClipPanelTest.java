package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.atomic.AtomicInteger;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.math.Vec3;
import tiger.render.ClipPlane;
import tiger.render.Clipping;

class CropClipPanelTest {
    @Test
    void slidersGiveTheCropBoxAndThePlaneFacesTheCamera() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            CropClipPanel p = new CropClipPanel();
            Camera camera = Camera.defaults();
            assertEquals(Clipping.NONE, p.clipping(camera), "at first nothing is cut");
            AtomicInteger edits = new AtomicInteger();
            p.addChangeListener(e -> edits.incrementAndGet());
            p.cropSlider(4).setValue(0.3);
            p.cropSlider(1).setValue(0.8);
            Clipping c = p.clipping(camera);
            assertEquals(new Vec3(0, 0, 0.3), c.cropMin());
            assertEquals(new Vec3(0.8, 1, 1), c.cropMax());
            assertEquals(2, edits.get(), "each slider edit is an event");
            p.cropSlider(2).setValue(0.7);
            p.cropSlider(3).setValue(0.6);
            c = p.clipping(camera);
            assertEquals(0.6, c.cropMin().y(), 1e-12, "a crossed pair keeps the box between them");
            assertEquals(0.7, c.cropMax().y(), 1e-12);
            p.cropSlider(3).setValue(0.7);
            assertEquals(
                    CropClipPanel.THINNEST,
                    p.clipping(camera).cropMax().y()
                            - p.clipping(camera).cropMin().y(),
                    1e-12);
            p.planeSwitch().setSelected(true);
            p.planeDepth().setValue(0.2);
            ClipPlane plane = p.clipping(camera).planes().get(0);
            Vec3 f = camera.forward();
            assertTrue(plane.keeps(f.times(0.25)) && !plane.keeps(f.times(0.15)), "keeps what lies beyond the depth");
            assertFalse(plane.keeps(camera.forward().times(-1)), "cuts what lies towards the eye");
        });
    }
}
