package org.mobiface.fuzz;

import org.mobiface.core.script.ScriptParser;

/** The script reader (markup and plain text, through MarkupReader) on any bytes. */
class ScriptParserFuzzTest {
    @ReaderFuzzTest
    void script(byte[] input) throws Exception {
        ReaderContract.holds(() -> ScriptParser.parse("fuzz.xml", input));
    }
}
