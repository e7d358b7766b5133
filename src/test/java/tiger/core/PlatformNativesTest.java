package tiger.core;

import static org.junit.jupiter.api.Assertions.assertNotNull;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The library's dependencies bring GlueGen's and JOGL's natives for every desktop platform, so an embedder adds
 * none: each platform's runtime and desktop-GL library is on the classpath where GlueGen's loader looks for it.
 */
class PlatformNativesTest {
    @ParameterizedTest(name = "{0}")
    @CsvSource({
        "windows-amd64, gluegen_rt.dll, jogl_desktop.dll",
        "macosx-universal, libgluegen_rt.dylib, libjogl_desktop.dylib",
        "linux-amd64, libgluegen_rt.so, libjogl_desktop.so",
        "linux-aarch64, libgluegen_rt.so, libjogl_desktop.so",
    })
    void nativesOfEveryDesktopPlatformAreOnTheClasspath(String platform, String gluegen, String jogl) {
        for (String library : new String[] {gluegen, jogl}) {
            String path = "natives/" + platform + "/" + library;
            assertNotNull(getClass().getClassLoader().getResource(path), path + " is missing from the classpath");
        }
    }
}
