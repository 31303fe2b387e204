package org.mobiface.android;

import static com.tngtech.archunit.core.domain.JavaClass.Predicates.belongToAnyOf;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAPackage;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAnyPackage;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.base.DescribedPredicate;
import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import java.nio.file.Paths;
import org.junit.Test;
import org.mobiface.emulator.DeviceProfile;

/**
 * The app is a second host of the core, not a copy: its classes use the Android API, the core (the
 * application itself is {@code core.app}), the FreeTTS adapter and, of the desktop, only the device
 * profile format (plain properties parsing); never the desktop's window, JOGL renderers,
 * javax.sound, AWT, the CLI or FreeTTS itself.
 */
public class HostBoundaryTest {
    @Test
    public void appUsesOnlyAndroidTheCoreAndTheProfileFormat() {
        JavaClasses app =
                new ClassFileImporter()
                        .importPath(
                                Paths.get(System.getProperty("mobiface.build", "target"))
                                        .resolve("classes"));
        noClasses()
                .that()
                .resideInAPackage("org.mobiface.android..")
                .should()
                .dependOnClassesThat(
                        resideInAnyPackage(
                                        "com.jogamp..",
                                        "java.awt..",
                                        "javax.swing..",
                                        "javax.sound..",
                                        "com.sun.speech..",
                                        "org.mobiface.cli..",
                                        "org.mobiface.export..",
                                        "org.mobiface.bench..")
                                .or(
                                        resideInAPackage("org.mobiface.emulator..")
                                                .and(
                                                        DescribedPredicate.not(
                                                                belongToAnyOf(
                                                                        DeviceProfile.class)))))
                .check(app);
    }
}
