package tiger.core;

/**
 * The one offscreen context GL tests share in a test JVM (creating one costs about a second on llvmpipe). It is
 * made on first use and lives until the JVM exits; tests dispose what they create and can check that with
 * {@link GLObjectCounter}.
 */
public final class GLTestContext {
    private static OffscreenContext context;

    private GLTestContext() {}

    public static synchronized OffscreenContext get() {
        if (context == null) context = OffscreenContext.create();
        return context;
    }
}
