package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import java.util.List;
import org.junit.jupiter.api.Test;

class ImageErrorTest {
    @Test
    void rmseAndMaxOverEveryChannelInUnitsOf255() {
        BufferedImage a = new BufferedImage(2, 1, BufferedImage.TYPE_INT_RGB),
                b = new BufferedImage(2, 1, BufferedImage.TYPE_INT_RGB);
        a.setRGB(0, 0, 0x0A0000); // red differs by 10 in one of six channels
        ImageError e = ImageError.between(a, b);
        assertEquals(Math.sqrt(100 / 6.0), e.rmse(), 1e-12);
        assertEquals(10, e.max());
        assertEquals(new ImageError(0, 0), ImageError.between(b, b));
    }

    @Test
    void poolingTakesTheRmseOfAllPixelsAndTheLargestMax() {
        ImageError pooled = ImageError.pooled(List.of(new ImageError(3, 5), new ImageError(4, 9)));
        assertEquals(Math.sqrt(12.5), pooled.rmse(), 1e-12);
        assertEquals(9, pooled.max());
    }

    @Test
    void imagesMustBeOfOneSize() {
        assertThrows(
                IllegalArgumentException.class,
                () -> ImageError.between(
                        new BufferedImage(2, 2, BufferedImage.TYPE_INT_RGB),
                        new BufferedImage(2, 1, BufferedImage.TYPE_INT_RGB)));
    }
}
