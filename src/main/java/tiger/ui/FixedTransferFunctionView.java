package tiger.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import tiger.tf.FixedTransferFunction;
import tiger.tf.TransferFunctionImage;

/**
 * A {@link FixedTransferFunction} shown read only: its image over a checkerboard — a 1D one as a strip, a 2D one
 * with gradient magnitude up — and a line on why it cannot be edited and what to do instead.
 */
final class FixedTransferFunctionView extends JPanel {
    private final Picture picture = new Picture();

    FixedTransferFunctionView() {
        super(new BorderLayout(0, 8));
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        add(picture, BorderLayout.CENTER);
        add(
                new JLabel(
                        "<html>This PNG has no sidecar (<i>NAME.png.json</i>), so it holds no control points or widgets to "
                                + "edit: it is used as the fixed image it is. Pick a preset to start an editable transfer function.</html>"),
                BorderLayout.SOUTH);
    }

    void setTransferFunction(FixedTransferFunction tf) {
        picture.show(tf);
    }

    private static final class Picture extends JComponent {
        private BufferedImage image;
        private boolean usesGradient;

        Picture() {
            setPreferredSize(new Dimension(480, 240));
        }

        void show(FixedTransferFunction tf) {
            TransferFunctionImage table = tf.image();
            int w = table.width(), h = table.height();
            float[] texels = table.texels();
            image = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
            for (int row = 0; row < h; row++) {
                for (int x = 0; x < w; x++) {
                    int at = (row * w + x) * 4;
                    image.setRGB(
                            x,
                            h - 1 - row,
                            RgbaColors.argb(texels[at], texels[at + 1], texels[at + 2], texels[at + 3]));
                }
            }
            usesGradient = tf.usesGradient();
            repaint();
        }

        @Override
        protected void paintComponent(Graphics graphics) {
            if (image == null) return;
            Graphics2D g = (Graphics2D) graphics.create();
            Rectangle area = usesGradient
                    ? new Rectangle(0, 0, getWidth(), getHeight())
                    : new Rectangle(0, getHeight() / 2 - 24, getWidth(), 48);
            g.setPaint(Checkerboard.paint());
            g.fill(area);
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
            g.drawImage(image, area.x, area.y, area.width, area.height, null);
            g.setColor(EditorColors.border());
            g.draw(area);
            g.dispose();
        }
    }
}
