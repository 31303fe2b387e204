package org.mobiface.speech.recorded;

import com.sun.jna.Library;
import com.sun.jna.Memory;
import com.sun.jna.Native;
import com.sun.jna.Pointer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.audio.Resampler;
import org.mobiface.core.script.Emotion;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * Lip-sync of a recording without a transcript: its phones recognised by PocketSphinx's phone-loop
 * ("allphone") decoder with the US English acoustic model and phone language model Debian ships
 * ({@code libpocketsphinx3}, {@code pocketsphinx-en-us}), the way Rhubarb Lip Sync's phonetic
 * recogniser does it (Huggins-Daines et al., "PocketSphinx: a free, real-time continuous speech
 * recognition system for hand-held devices", ICASSP 2006).
 *
 * <p>The library is loaded at run time through JNA and is optional: without it the command says
 * what to install or to give a transcript. Nothing is downloaded. The decoder works on 16 kHz
 * 16-bit audio (the recording is resampled) in 10 ms frames; each recognised phone becomes a {@link
 * TimedLabel} on the recording's clock, its CMU name lower-cased (the names FreeTTS uses), silences
 * and noises as {@code pau}. There are no words: a phone loop knows none.
 *
 * <p>Accuracy is a phone recogniser's (docs/alignment.md measures it against the same ground truth
 * as the aligner): much worse than alignment with a transcript. Not thread-safe: one decoder per
 * call, calls serialised.
 */
public final class PhoneRecognizer {
    /** Where Debian's pocketsphinx-en-us puts the model. */
    static final Path MODEL = Path.of("/usr/share/pocketsphinx/model/en-us");

    static final int RATE = 16000;

    /** Frames per second of PocketSphinx's front end. */
    static final int FRAME_RATE = 100;

    private static final String PAUSE = "pau";

    private PhoneRecognizer() {}

    interface SphinxBase extends Library {
        Pointer cmd_ln_init(Pointer inout, Pointer defn, int strict, Object... args);

        int cmd_ln_free_r(Pointer config);

        /** NULL silences the library's log (it would otherwise go to stderr or stdout). */
        void err_set_logfp(Pointer stream);
    }

    interface PocketSphinx extends Library {
        Pointer ps_args();

        Pointer ps_init(Pointer config);

        int ps_free(Pointer ps);

        int ps_start_utt(Pointer ps);

        int ps_process_raw(Pointer ps, short[] data, long n, int noSearch, int fullUtt);

        int ps_end_utt(Pointer ps);

        /** 5prealpha takes only ps; 0.8 also an out-score pointer (we pass one, harmless). */
        Pointer ps_seg_iter(Pointer ps, Pointer outScore);

        Pointer ps_seg_next(Pointer seg);

        String ps_seg_word(Pointer seg);

        void ps_seg_frames(Pointer seg, int[] start, int[] end);

        void ps_seg_free(Pointer seg);
    }

    private static final class Libraries {
        final SphinxBase base;
        final PocketSphinx ps;

        Libraries(SphinxBase base, PocketSphinx ps) {
            this.base = base;
            this.ps = ps;
        }
    }

    private static Libraries libraries;

    /** Whether the library and the model are here. */
    public static boolean available() {
        try {
            load("");
            return true;
        } catch (InvalidInputException e) {
            return false;
        }
    }

    private static synchronized Libraries load(String source) {
        if (!Files.isRegularFile(MODEL.resolve("en-us").resolve("mdef"))
                || !Files.isRegularFile(MODEL.resolve("en-us-phone.lm.bin"))) {
            throw InvalidInputException.of(
                    source,
                    "no transcript given, and recognising phones needs PocketSphinx's US English"
                            + " model (apt-get install pocketsphinx-en-us libpocketsphinx3), or give"
                            + " the transcript (--transcript FILE, --text, rhubarb -d FILE)");
        }
        if (libraries == null) {
            try {
                SphinxBase base = Native.load("sphinxbase", SphinxBase.class);
                base.err_set_logfp(null);
                libraries = new Libraries(base, Native.load("pocketsphinx", PocketSphinx.class));
            } catch (UnsatisfiedLinkError e) {
                throw InvalidInputException.of(
                        source,
                        "no transcript given, and recognising phones needs the PocketSphinx library"
                                + " (apt-get install libpocketsphinx3), or give the transcript"
                                + " (--transcript FILE, --text, rhubarb -d FILE)");
            }
        }
        return libraries;
    }

    /** The recording's phones, recognised. */
    public static synchronized Utterance recognise(PcmRecording rec, Consumer<String> messages) {
        Libraries lib = load(rec.source());
        float[] x = Resampler.resample(rec.toFloat(), rec.sampleRate(), RATE);
        short[] pcm = new short[x.length];
        for (int i = 0; i < x.length; i++) {
            pcm[i] = (short) Math.max(-32768, Math.min(32767, Math.round(x[i] * 32768)));
        }
        Pointer config =
                lib.base.cmd_ln_init(
                        null,
                        lib.ps.ps_args(),
                        1,
                        "-hmm",
                        MODEL.resolve("en-us").toString(),
                        "-allphone",
                        MODEL.resolve("en-us-phone.lm.bin").toString(),
                        "-allphone_ci",
                        "yes",
                        "-beam",
                        "1e-20",
                        "-pbeam",
                        "1e-20",
                        "-lw",
                        "2.0",
                        "-samprate",
                        String.valueOf(RATE),
                        "-logfn",
                        "/dev/null",
                        null);
        if (config == null) {
            throw new IllegalStateException("PocketSphinx refused its configuration");
        }
        Pointer ps = lib.ps.ps_init(config);
        if (ps == null) {
            lib.base.cmd_ln_free_r(config);
            throw new IllegalStateException("PocketSphinx could not load its model from " + MODEL);
        }
        List<String> names = new ArrayList<>();
        List<int[]> frames = new ArrayList<>();
        try {
            lib.ps.ps_start_utt(ps);
            lib.ps.ps_process_raw(ps, pcm, pcm.length, 0, 1);
            lib.ps.ps_end_utt(ps);
            Memory score = new Memory(8);
            int[] sf = new int[1];
            int[] ef = new int[1];
            for (Pointer seg = lib.ps.ps_seg_iter(ps, score);
                    seg != null;
                    seg = lib.ps.ps_seg_next(seg)) {
                lib.ps.ps_seg_frames(seg, sf, ef);
                names.add(lib.ps.ps_seg_word(seg));
                frames.add(new int[] {sf[0], ef[0]});
            }
        } finally {
            lib.ps.ps_free(ps);
            lib.base.cmd_ln_free_r(config);
        }
        Utterance u = toUtterance(rec, names, frames);
        messages.accept(
                String.format(
                        Locale.ROOT,
                        "%s: no transcript; %d phones recognised by PocketSphinx (phone loop, en-us)",
                        rec.source(),
                        u.phones().size()));
        return u;
    }

    /** Segments in 10 ms frames → gapless phones on the recording's clock. */
    static Utterance toUtterance(PcmRecording rec, List<String> names, List<int[]> frames) {
        long length = rec.length();
        int rate = rec.sampleRate();
        List<TimedLabel> phones = new ArrayList<>();
        long at = 0;
        for (int i = 0; i < names.size(); i++) {
            String phone = phoneName(names.get(i));
            long end =
                    Math.min(
                            length,
                            Math.round((frames.get(i)[1] + 1) * (double) rate / FRAME_RATE));
            if (end <= at) {
                continue;
            }
            int last = phones.size() - 1;
            if (last >= 0 && phones.get(last).label().equals(phone) && phone.equals(PAUSE)) {
                phones.set(last, new TimedLabel(phone, phones.get(last).start(), end));
            } else {
                phones.add(new TimedLabel(phone, at, end));
            }
            at = end;
        }
        if (at < length) {
            phones.add(new TimedLabel(PAUSE, at, length));
        }
        long first = -1;
        long lastEnd = 0;
        for (TimedLabel p : phones) {
            if (!p.label().equals(PAUSE)) {
                if (first < 0) {
                    first = p.start();
                }
                lastEnd = p.end();
            }
        }
        List<EmotionSpan> spans = new ArrayList<>();
        spans.add(new EmotionSpan(Emotion.NEUTRAL, 1.0, Math.max(0, first), Math.max(0, lastEnd)));
        List<TimedLabel> chunks = new ArrayList<>();
        chunks.add(new TimedLabel("speech", 0, length));
        return new Utterance(
                rate, rec.samples(), new ArrayList<>(), phones, new ArrayList<>(), spans, chunks);
    }

    /** CMU phone → FreeTTS's name: lower case; silence and noise → pau. */
    static String phoneName(String sphinx) {
        if (sphinx == null
                || sphinx.equals("SIL")
                || sphinx.startsWith("+")
                || sphinx.startsWith("<")) {
            return PAUSE;
        }
        return sphinx.toLowerCase(Locale.ROOT);
    }
}
