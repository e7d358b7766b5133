package tiger;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import javax.tools.Diagnostic;
import javax.tools.DiagnosticCollector;
import javax.tools.DocumentationTool;
import javax.tools.JavaFileObject;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Every public and protected type, method and field of the documented API packages has Javadoc with its
 * parameters, return value and checked exceptions: javadoc's doclint group "missing" reports nothing there.
 */
class ApiDocumentationTest {
    /** The packages held to it. */
    private static final List<String> PACKAGES = List.of(
            "tiger.math",
            "tiger.core",
            "tiger.volume",
            "tiger.volume.io",
            "tiger.volume.zarr",
            "tiger.volume.brick",
            "tiger.tf",
            "tiger.render",
            "tiger.ui");

    @Test
    void theApiPackagesHaveNoMissingDocumentation(@TempDir Path out) {
        DocumentationTool javadoc = ToolProvider.getSystemDocumentationTool();
        DiagnosticCollector<JavaFileObject> diagnostics = new DiagnosticCollector<>();
        List<String> options = new java.util.ArrayList<>(List.of(
                "-Xdoclint:missing",
                "-Xmaxwarns",
                "100000",
                "-quiet",
                "-d",
                out.toString(),
                "-sourcepath",
                "src/main/java",
                "-classpath",
                System.getProperty("java.class.path")));
        options.addAll(PACKAGES);
        boolean ran =
                javadoc.getTask(null, null, diagnostics, null, options, null).call();
        String problems = diagnostics.getDiagnostics().stream()
                .filter(d -> d.getKind() == Diagnostic.Kind.WARNING || d.getKind() == Diagnostic.Kind.ERROR)
                .map(d -> d.getSource().getName() + ":" + d.getLineNumber() + ": " + d.getMessage(null))
                .collect(Collectors.joining("\n"));
        assertTrue(ran, "javadoc ran:\n" + problems);
        assertEquals("", problems, "doclint 'missing' on " + PACKAGES);
    }
}
