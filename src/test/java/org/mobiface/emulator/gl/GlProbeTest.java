package org.mobiface.emulator.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The probe's decision: probe again only when a reset lost the ES profiles and a display holds. */
class GlProbeTest {

    /** Records the calls; the first probe loses the ES profiles when told to. */
    private static final class Recording implements GlProbe.Jogl {
        final List<String> calls = new ArrayList<>();
        final boolean lost;
        final boolean canHold;

        Recording(boolean lost, boolean canHold) {
            this.lost = lost;
            this.canHold = canHold;
        }

        @Override
        public void initSingleton() {
            calls.add("init");
        }

        @Override
        public void shutdown() {
            calls.add("shutdown");
        }

        @Override
        public boolean lostEsProfiles() {
            calls.add("lost?");
            return lost;
        }

        @Override
        public boolean holdDisplay() {
            calls.add("hold");
            return canHold;
        }
    }

    @Test
    void aProbeThatFindsTheEsProfilesIsKept() {
        Recording jogl = new Recording(false, true);
        assertFalse(GlProbe.probe(jogl));
        assertEquals(List.of("init", "lost?"), jogl.calls);
    }

    @Test
    void lostEsProfilesAreProbedAgainWithADisplayHeldOpen() {
        Recording jogl = new Recording(true, true);
        assertTrue(GlProbe.probe(jogl));
        assertEquals(List.of("init", "lost?", "hold", "shutdown", "init"), jogl.calls);
    }

    @Test
    void withoutAHeldDisplayTheFirstProbeStands() {
        Recording jogl = new Recording(true, false);
        assertFalse(GlProbe.probe(jogl));
        assertEquals(List.of("init", "lost?", "hold"), jogl.calls);
    }

    /** glibc's cache holds the names NUL-terminated among binary bytes. */
    private static Path cache(Path dir, String... names) throws IOException {
        StringBuilder b = new StringBuilder("glibc-ld.so.cache1.1\0\1\2");
        for (String n : names) {
            b.append(n).append('\0').append("\3/usr/lib/x86_64-linux-gnu/").append(n).append('\0');
        }
        Path f = dir.resolve("ld.so.cache");
        Files.write(f, b.toString().getBytes(StandardCharsets.ISO_8859_1));
        return f;
    }

    @Test
    void theEsLibrariesAreFoundInTheLinkersCache(@TempDir Path dir) throws IOException {
        assertTrue(GlProbe.esLibrariesInstalled(cache(dir, "libEGL.so.1", "libGLESv2.so.2"), null));
        assertFalse(
                GlProbe.esLibrariesInstalled(cache(dir, "libEGL.so.1", "libGLESv2.so.20"), null),
                "a longer name is another library");
        assertFalse(GlProbe.esLibrariesInstalled(cache(dir, "libEGL.so.1"), ""));
    }

    @Test
    void orInTheLibraryPath(@TempDir Path dir) throws IOException {
        Path lib = Files.createDirectories(dir.resolve("lib"));
        Path missing = dir.resolve("no-cache");
        assertFalse(GlProbe.esLibrariesInstalled(missing, lib.toString()));
        Files.createFile(lib.resolve("libEGL.so.1"));
        Files.createFile(lib.resolve("libGLESv2.so.2"));
        assertTrue(GlProbe.esLibrariesInstalled(missing, "/nowhere::" + lib));
        assertTrue(
                GlProbe.esLibrariesInstalled(cache(dir, "libEGL.so.1"), lib.toString()),
                "one from the cache, the other from the path");
    }
}
