package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The collapse queue's order, and a raised candidate taking its place among the others. */
class CollapseQueueTest {
    /** Pops every candidate as "u>v" in order. */
    private static String drain(CollapseQueue q) {
        StringBuilder sb = new StringBuilder();
        while (!q.isEmpty()) {
            sb.append(q.topFrom()).append('>').append(q.topTo()).append(' ');
            q.advance();
        }
        return sb.toString().trim();
    }

    @Test
    void popsByCostThenVertex() {
        CollapseQueue q = new CollapseQueue(4);
        q.set(0, new int[] {1, 2}, new double[] {3, 1}, 2, 0);
        q.set(3, new int[] {1}, new double[] {1}, 1, 0);
        q.set(1, new int[] {0}, new double[] {2}, 1, 0);
        assertEquals("0>2 3>1 1>0 0>1", drain(q));
    }

    /**
     * A raised candidate moves behind the cheaper ones of its own list and of the others, is marked
     * raised, and the list still gives its first cost to {@link CollapseQueue#listed}.
     */
    @Test
    void aRaisedCandidateTakesItsPlace() {
        CollapseQueue q = new CollapseQueue(3);
        q.set(0, new int[] {1, 2}, new double[] {1, 4}, 2, 5);
        q.set(1, new int[] {2}, new double[] {2}, 1, 5);
        assertEquals(0, q.topFrom());
        assertFalse(q.topRaised());
        q.raiseTop(3); // 0>1 now costs 3: behind 1>2 (2), ahead of 0>2 (4)
        assertEquals(1, q.topFrom());
        assertFalse(q.topRaised());
        assertEquals(1.0, q.listed(0, 1, 5), 0);
        assertTrue(Double.isNaN(q.listed(0, 1, 6)), "a list set before the collapse asked about");
        q.advance();
        assertEquals(0, q.topFrom());
        assertEquals(1, q.topTo());
        assertEquals(3.0, q.topCost(), 0);
        assertTrue(q.topRaised());
        q.advance();
        assertEquals(2, q.topTo());
        assertFalse(q.topRaised());
        assertEquals(4.0, q.topCost(), 0);
    }

    /** Setting a vertex's list again forgets what was raised in it. */
    @Test
    void settingAListAgainClearsItsRaises() {
        CollapseQueue q = new CollapseQueue(2);
        q.set(0, new int[] {1}, new double[] {1}, 1, 0);
        q.raiseTop(2);
        assertTrue(q.topRaised());
        q.set(0, new int[] {1}, new double[] {1}, 1, 1);
        assertFalse(q.topRaised());
        assertEquals(1.0, q.topCost(), 0);
    }
}
