package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;

class FacialTargetsTest {
    private static FacialTargets parse(String text) throws IOException {
        return FacialTargets.parse(
                new ByteArrayInputStream(text.getBytes(StandardCharsets.UTF_8)), "t.txt");
    }

    @Test
    void builtInTableHasEveryTargetInOrder() {
        FacialTargets t = FacialTargets.builtIn();
        assertEquals(java.util.Arrays.asList(DefaultHeadTest.TARGETS).size(), t.names().size());
        for (String name : DefaultHeadTest.TARGETS) {
            assertTrue(t.names().contains(name), name);
        }
        assertEquals("neutral", t.names().get(0));
        assertTrue(t.recipe("neutral").isEmpty());
        assertEquals(768, t.recipe("blink").get(Fap.CLOSE_T_L_EYELID));
        assertEquals(256, t.recipe("blink").get(Fap.CLOSE_B_R_EYELID));
    }

    @Test
    void readsRowsWithComments() throws IOException {
        FacialTargets t = parse("# header\n\nsmile  stretch_l_cornerlip=120 open_jaw=-3 # why\n");
        assertEquals(1, t.names().size());
        assertEquals(120, t.recipe("smile").get(Fap.STRETCH_L_CORNERLIP));
        assertEquals(-3, t.recipe("smile").get(Fap.OPEN_JAW));
        assertNull(t.recipe("frown"));
    }

    @Test
    void unknownParameterIsReportedWithLineAndColumn() {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> parse("a open_jaw=1\nb  wiggle_ear=3\n"));
        assertTrue(e.getMessage().contains("t.txt"), e.getMessage());
        assertTrue(e.getMessage().contains("2"), e.getMessage());
        assertTrue(e.getMessage().contains("4"), e.getMessage());
        assertTrue(e.getMessage().contains("wiggle_ear"), e.getMessage());
    }

    @Test
    void malformedValuesAndDuplicatesAreRefused() {
        assertThrows(InvalidInputException.class, () -> parse("a open_jaw\n"));
        assertThrows(InvalidInputException.class, () -> parse("a open_jaw=x\n"));
        assertThrows(InvalidInputException.class, () -> parse("a open_jaw=99999\n"));
        assertThrows(InvalidInputException.class, () -> parse("a open_jaw=1\na open_jaw=2\n"));
    }

    @Test
    void everyFapNameRoundTrips() {
        for (Fap f : Fap.values()) {
            assertEquals(f, Fap.byName(f.fapName()));
        }
        assertNull(Fap.byName("nope"));
    }
}
