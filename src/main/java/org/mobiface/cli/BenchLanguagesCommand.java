package org.mobiface.cli;

import java.util.List;
import java.util.concurrent.Callable;
import org.mobiface.bench.LanguageSynthesis;
import org.mobiface.core.InvalidInputException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code mobiface bench languages}: espeak-ng's real-time factor against FreeTTS, per language. */
@Command(
        name = "languages",
        mixinStandardHelpOptions = true,
        description = {
            "Synthesis real-time factors: FreeTTS kevin16 and espeak-ng on the same English "
                    + "paragraph in the same run, then espeak-ng on a paragraph of similar spoken length in "
                    + "each language (de, fr, es, pt-br, cmn, ja, ru, hi, ar); ratios to FreeTTS's warm "
                    + "factor. Needs libespeak-ng1."
        })
final class BenchLanguagesCommand implements Callable<Integer> {
    @Option(
            names = "--runs",
            defaultValue = "5",
            description = "Warm speaks per voice (median reported; default ${DEFAULT-VALUE}).")
    int runs;

    @Override
    public Integer call() {
        if (runs < 1 || runs > 100) {
            throw InvalidInputException.inField("command line", "--runs", "expected 1 to 100");
        }
        List<LanguageSynthesis.Row> rows = LanguageSynthesis.measure(runs);
        double baseline = rows.get(0).warmRtf();
        BenchCommand.PrintFormat out = new BenchCommand.PrintFormat();
        out.line(
                "| language | engine, voice | letters | audio | allocate | cold RTF | warm RTF"
                        + " (median of %d) | warm RTF / FreeTTS English |",
                runs);
        out.line("|---|---|---|---|---|---|---|---|");
        for (LanguageSynthesis.Row r : rows) {
            out.line(
                    "| %s | %s %s | %d | %.2f s | %.3f s | %.4f | %.4f | %.3f |",
                    r.language,
                    r.engine,
                    r.voice,
                    r.letters,
                    r.audioSeconds,
                    r.allocateSeconds,
                    r.coldRtf(),
                    r.warmRtf(),
                    r.warmRtf() / baseline);
        }
        return 0;
    }
}
