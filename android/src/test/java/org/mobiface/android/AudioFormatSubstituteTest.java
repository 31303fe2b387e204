package org.mobiface.android;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import java.io.IOException;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.junit.Test;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.Utterance;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * FreeTTS speaks with the app's own {@code javax.sound.sampled.AudioFormat} and nothing else of
 * javax.sound, as it must on Android: the app's speech classes, FreeTTS and the core run in a class
 * loader that serves javax.sound.sampled only from the app's substitute and refuses the rest of
 * javax.sound, and give the desktop's phones and sample count for the paper's sample. (Plain JVM,
 * no Robolectric: the loader is the point.)
 */
public class AudioFormatSubstituteTest {
    /** Child-first for javax.sound: the substitute or nothing; everything else as usual. */
    static final class AndroidLikeLoader extends URLClassLoader {
        final Set<String> soundRequested = new TreeSet<>();

        AndroidLikeLoader(URL[] urls) {
            super(urls, ClassLoader.getPlatformClassLoader());
        }

        @Override
        protected Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
            if (name.startsWith("javax.sound.")) {
                synchronized (getClassLoadingLock(name)) {
                    soundRequested.add(name);
                    Class<?> c = findLoadedClass(name);
                    return c != null ? c : findClass(name); // the substitute, or not found
                }
            }
            return super.loadClass(name, resolve);
        }
    }

    @Test
    public void freeTtsSpeaksWithTheSubstituteAndGivesTheDesktopsUtterance() throws Exception {
        Path build = Paths.get(System.getProperty("mobiface.build", "target"));
        List<URL> urls = new ArrayList<>();
        urls.add(build.resolve("substitute-classes").toUri().toURL());
        urls.add(build.resolve("classes").toUri().toURL());
        urls.add(Models.home().resolve("target/mobiface.jar").toUri().toURL()); // core, adapter
        urls.add(jarOf(com.sun.speech.freetts.Voice.class));
        String paper =
                new String(
                        Files.readAllBytes(Models.home().resolve("examples/paper.xml")),
                        StandardCharsets.UTF_8);
        try (AndroidLikeLoader loader = new AndroidLikeLoader(urls.toArray(new URL[0]))) {
            Class<?> speech = loader.loadClass("org.mobiface.android.AndroidSpeech");
            java.lang.reflect.Constructor<?> make = speech.getDeclaredConstructor();
            make.setAccessible(true);
            Object s = make.newInstance();
            Method speak = speech.getDeclaredMethod("speak", String.class, String.class);
            speak.setAccessible(true);
            Object u = speak.invoke(s, "paper.xml", paper);

            Class<?> format = loader.loadClass("javax.sound.sampled.AudioFormat");
            assertSame("the app's AudioFormat, not the JDK's", loader, format.getClassLoader());
            assertEquals(
                    "FreeTTS needs no other javax.sound class",
                    new TreeSet<>(
                            List.of(
                                    "javax.sound.sampled.AudioFormat",
                                    "javax.sound.sampled.AudioFormat$Encoding")),
                    loader.soundRequested);

            FreeTTSSynthesizer desktop = new FreeTTSSynthesizer("kevin16");
            desktop.allocate();
            Utterance d = desktop.speak(ScriptParser.parse("paper.xml", paper), null);
            desktop.deallocate();
            assertEquals(d.length(), (int) u.getClass().getMethod("length").invoke(u));
            assertEquals(
                    d.phones().toString(), u.getClass().getMethod("phones").invoke(u).toString());
            assertTrue(d.phones().size() > 20);
        }
    }

    private static URL jarOf(Class<?> c) throws IOException {
        return c.getProtectionDomain().getCodeSource().getLocation();
    }
}
