package org.mobiface.core;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/**
 * The core is what an Android app reuses unchanged (DESIGN.md): it must not touch a desktop API, an
 * engine or a library that an Android app would not have. The build checks the same classes against
 * the Android API 26 signature (animal-sniffer); this test names the forbidden packages.
 */
class CorePlatformNeutralityTest {
    private static final JavaClasses CORE =
            new ClassFileImporter()
                    .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                    .importPackages("org.mobiface.core");

    @Test
    void coreUsesNoDesktopApiEngineOrCliLibrary() {
        noClasses()
                .that()
                .resideInAPackage("org.mobiface.core..")
                .should()
                .dependOnClassesThat()
                .resideInAnyPackage(
                        "java.awt..",
                        "javax.swing..",
                        "javax.sound..",
                        "javax.imageio..",
                        "com.jogamp..",
                        "jogamp..",
                        "com.sun.speech..",
                        "de.dfki..",
                        "picocli..",
                        "com.fasterxml..",
                        "org.openjdk.jmh..")
                .because("the core is platform-neutral: an Android app reuses it unchanged")
                .check(CORE);
    }

    @Test
    void coreDependsOnNothingOutsideTheCore() {
        noClasses()
                .that()
                .resideInAPackage("org.mobiface.core..")
                .should()
                .dependOnClassesThat()
                .resideInAnyPackage(
                        "org.mobiface.cli..",
                        "org.mobiface.emulator..",
                        "org.mobiface.export..",
                        "org.mobiface.speech..")
                .because("backends implement the core's interfaces, never the other way round")
                .check(CORE);
    }

    @Test
    void theRulesCoverEveryCorePackageIncludingTheRigAndTheApp() {
        // A rule over classes that were not imported would pass vacuously.
        for (String p : new String[] {"rig", "app", "mesh", "anim", "format", "head", "mpeg4"}) {
            assertTrue(CORE.containPackage("org.mobiface.core." + p), p);
        }
    }
}
