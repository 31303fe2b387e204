package org.mobiface.android;

import static com.tngtech.archunit.core.domain.JavaClass.Predicates.belongToAnyOf;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAPackage;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAnyPackage;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.base.DescribedPredicate;
import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import java.nio.file.Paths;
import org.junit.Test;
import org.mobiface.emulator.AnimationClock;
import org.mobiface.emulator.AudioLine;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.FrameTimings;
import org.mobiface.emulator.Midlet;
import org.mobiface.emulator.MidletHost;
import org.mobiface.emulator.RenderLoop;
import org.mobiface.emulator.SpeechPlayer;
import org.mobiface.emulator.TalkingHeadMidlet;
import org.mobiface.emulator.TargetBinding;
import org.mobiface.emulator.WallClock;

/**
 * The app is a second host of the core, not a copy: its classes use the Android API, the core, the
 * FreeTTS adapter, and (until they move into the core, issue 8) the desktop's host seams that use
 * nothing but the core (MIDlet lifecycle, render loop, clocks, the talking head, the audio line and
 * player, the target binding, the device profile); never the desktop's window, JOGL renderers,
 * javax.sound, AWT, the CLI or FreeTTS itself.
 */
public class HostBoundaryTest {
    private static final String[] SEAMS = {
        "Midlet",
        "MidletHost",
        "RenderLoop",
        "AnimationClock",
        "WallClock",
        "FrameTimings",
        "AudioLine",
        "SpeechPlayer",
        "TalkingHeadMidlet",
        "TargetBinding",
        "DeviceProfile"
    };

    @Test
    public void appUsesOnlyAndroidTheCoreAndTheSharedHostSeams() {
        JavaClasses app =
                new ClassFileImporter()
                        .importPath(
                                Paths.get(System.getProperty("mobiface.build", "target"))
                                        .resolve("classes"));
        DescribedPredicate<JavaClass> seam =
                belongToAnyOf(
                        Midlet.class,
                        MidletHost.class,
                        RenderLoop.class,
                        AnimationClock.class,
                        WallClock.class,
                        FrameTimings.class,
                        AudioLine.class,
                        SpeechPlayer.class,
                        TalkingHeadMidlet.class,
                        TargetBinding.class,
                        DeviceProfile.class);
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
                                        "org.mobiface.emulator.gl..")
                                .or(
                                        resideInAPackage("org.mobiface.emulator")
                                                .and(DescribedPredicate.not(seam))))
                .check(app);
    }
}
