package tiger;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.Architectures.layeredArchitecture;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/**
 * The layers of the main code, each using only those below it:
 *
 * <pre>
 * tiger.math                      GL-free maths and colour values
 * tiger.core                      the GL toolkit (JOGL)
 * tiger.volume, tiger.volume.io   the volume model and its readers, GL-free
 * tiger.tf                        transfer functions, GL-free; may read a volume's value range
 * tiger.render                    the GPU renderer and the GL-free CPU reference
 * tiger.ui                        Swing
 * tiger.bench, tiger.cli          the applications; the CLI starts the benchmark, never the reverse
 * tiger.examples                  example programs, used by nothing
 * </pre>
 *
 * and the GL-free code (maths, volume, transfer functions, the CPU reference) touches neither JOGL nor the toolkit,
 * so it can be tested, mutated and reused without a GL context.
 */
@AnalyzeClasses(packages = "tiger", importOptions = ImportOption.DoNotIncludeTests.class)
class LayersTest {
    /** The classes of tiger.render that the CPU reference is made of. */
    private static final String[] REFERENCE = {
        "tiger.render.ReferenceRenderer",
        "tiger.render.ReferenceResult",
        "tiger.render.RayIntegrator",
        "tiger.render.VolumeField",
        "tiger.render.VolumeBox",
        "tiger.render.BlockGrid",
        "tiger.render.Occupancy",
        "tiger.render.JitterHash",
        "tiger.render.Shading",
        "tiger.render.RenderSettings",
        "tiger.render.CompositingMode",
        "tiger.render.GradientSource",
        "tiger.render.ImageDifference"
    };

    @ArchTest
    static final ArchRule layers = layeredArchitecture()
            .consideringOnlyDependenciesInLayers()
            .layer("math")
            .definedBy("tiger.math..")
            .layer("core")
            .definedBy("tiger.core..")
            .layer("volume")
            .definedBy("tiger.volume..")
            .layer("tf")
            .definedBy("tiger.tf..")
            .layer("render")
            .definedBy("tiger.render..")
            .layer("ui")
            .definedBy("tiger.ui..")
            .layer("bench")
            .definedBy("tiger.bench..")
            .layer("cli")
            .definedBy("tiger.cli..")
            .layer("examples")
            .definedBy("tiger.examples..")
            .whereLayer("examples")
            .mayNotBeAccessedByAnyLayer()
            .whereLayer("cli")
            .mayNotBeAccessedByAnyLayer()
            .whereLayer("bench")
            .mayOnlyBeAccessedByLayers("cli")
            .whereLayer("ui")
            .mayOnlyBeAccessedByLayers("bench", "cli", "examples")
            .whereLayer("render")
            .mayOnlyBeAccessedByLayers("ui", "bench", "cli", "examples")
            .whereLayer("tf")
            .mayOnlyBeAccessedByLayers("render", "ui", "bench", "cli", "examples")
            .whereLayer("volume")
            .mayOnlyBeAccessedByLayers("tf", "render", "ui", "bench", "cli", "examples")
            .whereLayer("core")
            .mayOnlyBeAccessedByLayers("render", "ui", "bench", "cli", "examples");

    @ArchTest
    static final ArchRule glFreeModels = noClasses()
            .that()
            .resideInAnyPackage("tiger.math..", "tiger.volume..", "tiger.tf..")
            .should()
            .dependOnClassesThat()
            .resideInAnyPackage("com.jogamp..", "jogamp..", "tiger.core..")
            .as("the maths, volume and transfer-function code touches neither JOGL nor the GL toolkit");

    @ArchTest
    static final ArchRule glFreeReference = noClasses()
            .that()
            .haveNameMatching(nested(REFERENCE))
            .should()
            .dependOnClassesThat()
            .resideInAnyPackage("com.jogamp..", "jogamp..", "tiger.core..")
            .as("the CPU reference renderer touches neither JOGL nor the GL toolkit");

    /** A regular expression matching the named classes and their nested classes. */
    private static String nested(String[] names) {
        return "(" + String.join("|", names).replace(".", "\\.") + ")(\\$.*)?";
    }
}
