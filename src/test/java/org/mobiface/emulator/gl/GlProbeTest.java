package org.mobiface.emulator.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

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
}
