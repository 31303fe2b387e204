package org.mobiface.android;

import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Speech on the phone as the paper did it: the text (plain, or the project's tagged markup) is
 * parsed by the core, spoken by the same FreeTTS adapter the desktop uses (kevin16, the voice built
 * from its directory class; FreeTTS's only need of javax.sound, {@code AudioFormat}, is supplied by
 * the app), and turned into the core's {@link Performance} with the default viseme set and
 * animation options. Not thread-safe: one synthesis thread.
 */
final class AndroidSpeech implements AutoCloseable {
    private final FreeTTSSynthesizer synth =
            new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE);
    private final VisemeSet set = VisemeSets.resolve(VisemeSets.DEFAULT);
    private final AnimationOptions options = AnimationOptions.defaults();

    VisemeSet visemeSet() {
        return set;
    }

    AnimationOptions options() {
        return options;
    }

    /**
     * @throws org.mobiface.core.InvalidInputException for markup that does not parse
     */
    Utterance speak(String sourceName, String text) {
        Script s = ScriptParser.parse(sourceName, text);
        synth.allocate(); // once; loads the voice and the lexicon
        return synth.speak(s, null);
    }

    Performance perform(String sourceName, String text) {
        return Performance.of(speak(sourceName, text), set, options);
    }

    @Override
    public void close() {
        synth.deallocate();
    }
}
