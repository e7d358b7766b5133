package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import javax.swing.JComponent;
import javax.swing.RepaintManager;
import org.assertj.swing.edt.GuiActionRunner;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.tf.TransferFunction1D;
import tiger.tf.TransferFunctionPresets;

/**
 * What a thumb drag repaints (issue 12: the EDT stalled repainting the whole slider at every drag event): only the
 * columns the edit changed, and painting just that area over the old picture gives the new picture exactly.
 */
@Tag("ui")
class GradientSliderPaintTest {
    private static final int WIDTH = 464, HEIGHT = 272;

    @BeforeAll
    static void needsDisplay() {
        UiTests.assumeDisplay();
    }

    @Test
    void aThumbMoveRepaintsOnlyWhatChangedAndThatAreaAloneGivesTheNewPicture() {
        GuiActionRunner.execute(() -> {
            TransferFunctionModel<TransferFunction1D> model =
                    new TransferFunctionModel<>(TransferFunctionPresets.middleBand());
            GradientSlider slider = new GradientSlider(model);
            long[] counts = new long[256];
            for (int i = 0; i < counts.length; i++) counts[i] = 1 + (i * 7919L) % 5000;
            slider.setBackdrop(new HistogramPainter(counts));
            slider.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12)); // no parent to inherit one from
            slider.setSize(WIDTH, HEIGHT);
            slider.setSelectedIndex(1);
            BufferedImage before = paint(slider, null, null);

            Rectangle area = dirtyAreaOf(slider, () -> {
                TransferFunction1D tf = model.getValue();
                model.setValue(tf.withPoint(1, tf.point(1).withPosition(0.48)), true);
            });
            BufferedImage after = paint(slider, null, null);
            BufferedImage patched = paint(slider, copy(before), area);

            assertNotNull(area, "the edit asked for no repaint");
            int changed = 0;
            for (int y = 0; y < HEIGHT; y++) {
                for (int x = 0; x < WIDTH; x++) {
                    if (before.getRGB(x, y) == after.getRGB(x, y)) continue;
                    changed++;
                    assertTrue(area.contains(x, y), "pixel " + x + "," + y + " changed outside " + area);
                }
            }
            assertTrue(changed > 0, "moving a thumb changed no pixel");
            // the thumb moved from 0.46 to 0.48 of the value range: the TF changed between 0.38 and 0.54
            assertTrue(area.width < WIDTH / 4, "repainted " + area.width + " of " + WIDTH + " columns");
            for (int y = 0; y < HEIGHT; y++) {
                for (int x = 0; x < WIDTH; x++) {
                    assertEquals(after.getRGB(x, y), patched.getRGB(x, y), "pixel " + x + "," + y);
                }
            }
            return null;
        });
    }

    /** The union of the regions {@code edit} asks the repaint manager to repaint on {@code c}, or null for none. */
    private static Rectangle dirtyAreaOf(JComponent c, Runnable edit) {
        Rectangle[] area = {null};
        RepaintManager previous = RepaintManager.currentManager(c);
        RepaintManager.setCurrentManager(new RepaintManager() {
            @Override
            public void addDirtyRegion(JComponent on, int x, int y, int w, int h) {
                if (on != c) return;
                Rectangle r = new Rectangle(x, y, w, h);
                area[0] = area[0] == null ? r : area[0].union(r);
            }
        });
        try {
            edit.run();
        } finally {
            RepaintManager.setCurrentManager(previous);
        }
        return area[0];
    }

    /** {@code c} painted over {@code onto} (a new opaque white image if null), within {@code clip} if not null. */
    private static BufferedImage paint(JComponent c, BufferedImage onto, Rectangle clip) {
        BufferedImage image = onto != null ? onto : new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        if (onto == null) {
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, WIDTH, HEIGHT);
        }
        if (clip != null) {
            g.clip(clip);
            g.setColor(Color.WHITE);
            g.fill(clip);
        }
        c.paint(g);
        g.dispose();
        return image;
    }

    private static BufferedImage copy(BufferedImage image) {
        BufferedImage copy = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        copy.getGraphics().drawImage(image, 0, 0, null);
        return copy;
    }
}
