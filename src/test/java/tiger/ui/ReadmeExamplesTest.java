package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Frame;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import javax.swing.JFrame;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;
import org.assertj.swing.edt.GuiActionRunner;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunctionPresets;

/**
 * The README's "Embedding" examples, as they stand there: each ```java block is compiled against the test classpath
 * and its main run on a volume written here, a sphere of value 1 (radius 0.4 of the box) in a 32³ grid of 0.
 */
class ReadmeExamplesTest {
    private static final int N = 32;

    @TempDir
    Path dir;

    /**
     * The headless example renders a MIP of the sphere: the centre pixel's ray crosses the sphere, whose voxels
     * are all 1, so it is white exactly; the corner pixel's ray misses the box and shows the black background.
     */
    @Test
    @Tag("gl")
    void theHeadlessExampleRendersAPng() throws Exception {
        Path png = dir.resolve("mip.png");
        run("HeadlessExample", sphere().toString(), png.toString());
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(512, image.getWidth());
        assertEquals(0xFFFFFF, image.getRGB(256, 256) & 0xFFFFFF, "centre pixel");
        assertEquals(0x000000, image.getRGB(0, 0) & 0xFFFFFF, "corner pixel");
    }

    /** The Swing example shows a frame with the view and the editor, and an edit in the editor reaches the view. */
    @Test
    @Tag("ui")
    void theSwingExampleShowsAFrameWiredToTheEditor() throws Exception {
        UiTests.assumeDisplay();
        String volume = sphere().toString();
        run("SwingExample", volume);
        AtomicReference<JFrame> shown = new AtomicReference<>();
        long deadline = System.nanoTime() + 30_000_000_000L;
        while (shown.get() == null && System.nanoTime() < deadline) {
            GuiActionRunner.execute(() -> {
                for (Frame f : Frame.getFrames()) {
                    if (f.isShowing() && f.getTitle().equals("Tiger DVR - " + volume)) shown.set((JFrame) f);
                }
            });
            Thread.sleep(100);
        }
        JFrame frame = shown.get();
        assertNotNull(frame, "the example's frame is showing");
        try {
            boolean wired = GuiActionRunner.execute(() -> {
                VolumeView view = UiTests.find(frame.getContentPane(), VolumeView.class);
                TransferFunctionEditor editor = UiTests.find(frame.getContentPane(), TransferFunctionEditor.class);
                editor.getModel().setValue(TransferFunctionPresets.highBand());
                return view.settings()
                        .transferFunction1D()
                        .equals(TransferFunctionPresets.highBand().bake(TransferFunction.DEFAULT_RESOLUTION));
            });
            assertTrue(wired, "the view shows the TF set in the editor");
        } finally {
            GuiActionRunner.execute(frame::dispose);
        }
    }

    /** Writes the sphere as a MetaImage file with its voxels inline, and returns its path. */
    private Path sphere() throws IOException {
        byte[] voxels = new byte[N * N * N];
        for (int k = 0, i = 0; k < N; k++) {
            for (int y = 0; y < N; y++) {
                for (int x = 0; x < N; x++, i++) {
                    double cx = (x + 0.5) / N - 0.5, cy = (y + 0.5) / N - 0.5, cz = (k + 0.5) / N - 0.5;
                    voxels[i] = (byte) (cx * cx + cy * cy + cz * cz <= 0.16 ? 1 : 0);
                }
            }
        }
        String header = "ObjectType = Image\nNDims = 3\nDimSize = " + N + " " + N + " " + N
                + "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
        Path file = dir.resolve("sphere.mha");
        byte[] head = header.getBytes(StandardCharsets.US_ASCII);
        byte[] all = Arrays.copyOf(head, head.length + voxels.length);
        System.arraycopy(voxels, 0, all, head.length, voxels.length);
        Files.write(file, all);
        return file;
    }

    /** Compiles the README's example {@code className} and runs its main with {@code args}. */
    private void run(String className, String... args) throws Exception {
        Path source = dir.resolve("src").resolve(className + ".java"), classes = dir.resolve("classes");
        Files.createDirectories(source.getParent());
        Files.createDirectories(classes);
        Files.writeString(source, example(className));
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        int status = javac.run(
                null,
                null,
                null,
                "-classpath",
                System.getProperty("java.class.path"),
                "-d",
                classes.toString(),
                source.toString());
        assertEquals(0, status, className + " from README.md compiles");
        URLClassLoader loader = new URLClassLoader(
                new URL[] {classes.toUri().toURL()}, getClass().getClassLoader());
        Method main = loader.loadClass(className).getMethod("main", String[].class);
        main.invoke(null, (Object) args);
    }

    /** The ```java block of README.md's "Embedding" section that declares {@code className}. */
    private static String example(String className) throws IOException {
        String readme = Files.readString(Path.of("README.md"));
        int start = readme.indexOf("\n## Embedding\n");
        assertTrue(start >= 0, "README.md has an Embedding section");
        int end = readme.indexOf("\n## ", start + 1);
        String section = readme.substring(start, end < 0 ? readme.length() : end);
        Matcher block = Pattern.compile("```java\n(.*?)```", Pattern.DOTALL).matcher(section);
        List<String> found = new java.util.ArrayList<>();
        while (block.find()) {
            if (block.group(1).contains("public class " + className + " ")) return block.group(1);
            found.add(block.group(1)
                    .lines()
                    .filter(l -> l.startsWith("public class"))
                    .findFirst()
                    .orElse("?"));
        }
        throw new AssertionError("no java block declares " + className + " in README.md's Embedding section: " + found);
    }
}
