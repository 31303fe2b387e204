package org.mobiface;

import static com.tngtech.archunit.base.DescribedPredicate.not;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.belongToAnyOf;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAPackage;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;
import org.mobiface.core.render.Framing;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.EmulatorSession;
import org.mobiface.emulator.EmulatorWindow;
import org.mobiface.emulator.SpeechPlayer;
import org.mobiface.emulator.gl.BareMeshDraw;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.GlInfo;
import org.mobiface.emulator.gl.GlUnavailableException;
import org.mobiface.emulator.gl.OffscreenRenderer;

/**
 * The layers above the core (DESIGN.md's flow): the command line, the exporters and the benchmarks
 * reach the desktop host only through its entry points (a device profile, a session, an offscreen
 * renderer and what it reports), never through its internals; and no package cycles, so a host can
 * be replaced (the Android app) without the others following. The core's own rules are in {@link
 * org.mobiface.core.CorePlatformNeutralityTest}.
 */
class LayeringTest {
    private static final JavaClasses MAIN =
            new ClassFileImporter()
                    .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                    .importPackages("org.mobiface");

    @Test
    void cliAndBenchReachTheDesktopHostOnlyThroughItsEntryPoints() {
        noClasses()
                .that()
                .resideInAnyPackage("org.mobiface.cli..", "org.mobiface.bench..")
                .should()
                .dependOnClassesThat(
                        resideInAPackage("org.mobiface.emulator..")
                                .and(
                                        not(
                                                belongToAnyOf(
                                                        DeviceProfile.class,
                                                        EmulatorSession.class,
                                                        EmulatorWindow.class,
                                                        SpeechPlayer.class,
                                                        GlApi.class,
                                                        Framing.class,
                                                        GlInfo.class,
                                                        GlUnavailableException.class,
                                                        OffscreenRenderer.class,
                                                        BareMeshDraw.class))))
                .because("the host's internals (renderers, skins, sound) may change freely")
                .check(MAIN);
    }

    @Test
    void exportUsesNoDesktopHostButTheOffscreenRenderer() {
        noClasses()
                .that()
                .resideInAPackage("org.mobiface.export..")
                .should()
                .dependOnClassesThat(
                        resideInAPackage("org.mobiface.emulator..")
                                .and(
                                        not(
                                                belongToAnyOf(
                                                        GlApi.class,
                                                        Framing.class,
                                                        OffscreenRenderer.class))))
                .because(
                        "exporters write files; the window, the session and the sound are not theirs")
                .check(MAIN);
    }

    @Test
    void noPackageCycles() {
        slices().matching("org.mobiface.(**)")
                .should()
                .beFreeOfCycles()
                .because("each package depends only on those before it in the flow")
                .check(MAIN);
    }
}
