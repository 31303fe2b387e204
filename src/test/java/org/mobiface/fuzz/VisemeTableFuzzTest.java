package org.mobiface.fuzz;

import org.mobiface.core.viseme.VisemeSets;

/** The viseme table reader (docs/visemes.md) on any bytes. */
class VisemeTableFuzzTest {
    @ReaderFuzzTest
    void table(byte[] input) throws Exception {
        ReaderContract.holds(() -> VisemeSets.read("fuzz.visemes", input));
    }
}
