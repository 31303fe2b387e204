package org.mobiface.core.anim;

import java.util.HashMap;
import java.util.Locale;
import java.util.Map;

/**
 * The articulatory classes of the speech engine's phones (CMU/ARPAbet names, as FreeTTS emits them)
 * with their coarticulation parameters: the data table of {@link CoarticulatedVisemeTrack}.
 *
 * <p>Columns: the phones; dominance magnitude α (how strongly the phone insists on its own mouth
 * shape against its neighbours); anticipatory rate θ⁻ and carry-over rate θ⁺ in 1/s (how fast its
 * dominance decays before and after its core: a small θ⁻ means the shape is prepared early); and,
 * for the classes whose contact a viewer checks, the share of the phone held at full contact and
 * the longest ramp into and out of it. The numbers are chosen, not fitted: Cohen &amp; Massaro
 * (1993) give the form, not a table for these phones. docs/animation.md repeats the table.
 *
 * <p>Immutable and thread-safe.
 */
enum PhoneClass {
    // Silence holds the mouth at rest but yields to neighbours in short pauses.
    SILENCE("pau h# sil sp brth", 0.6, 30, 30, 0, 0),
    // Lips must close: the strongest, fastest dominance, and closure is guaranteed over the whole
    // phone (the lips are shut for all of a stop's closure and a nasal's murmur), ramping in and
    // out over at most 60 ms outside it.
    BILABIAL("b m p em", 1.0, 30, 40, 1.0, 0.06),
    // Lower lip to upper teeth for the whole frication: guaranteed over the whole phone.
    LABIODENTAL("f v", 1.0, 30, 40, 1.0, 0.06),
    // Lip rounding is prepared early, across the consonants before it: slow anticipatory rate.
    ROUNDED("uw uh ow oy w", 1.0, 12, 25, 0, 0),
    // Rhotics round the lips a little and are anticipated a little.
    RHOTIC("r er axr", 0.7, 20, 25, 0, 0),
    // Open vowels: the jaw shape carries the syllable.
    OPEN_VOWEL("aa ae ah ao aw ay", 0.9, 25, 25, 0, 0),
    // Spread and central vowels.
    SPREAD_VOWEL("eh ey ih iy ax ix", 0.8, 25, 25, 0, 0),
    // Post-alveolars protrude the lips visibly.
    POSTALVEOLAR("ch jh sh zh", 0.8, 25, 30, 0, 0),
    // Tongue between the teeth is visible, the lips are free.
    DENTAL("th dh", 0.7, 30, 30, 0, 0),
    // Tongue sounds behind the lips: weak dominance lets the neighbouring vowels shape the mouth.
    LINGUAL("t d n s z l el en k g ng nx dx y", 0.45, 35, 35, 0, 0),
    // /h/ has no mouth shape of its own: it takes the next vowel's.
    GLOTTAL("hh", 0.2, 40, 40, 0, 0),
    // Any phone not listed above: middling values, no constraint.
    OTHER("", 0.6, 30, 30, 0, 0);

    private static final Map<String, PhoneClass> BY_PHONE = new HashMap<>();

    static {
        for (PhoneClass c : values()) {
            for (String p : c.phones) {
                if (!p.isEmpty() && BY_PHONE.put(p, c) != null) {
                    throw new ExceptionInInitializerError("phone " + p + " in two classes");
                }
            }
        }
    }

    private final String[] phones;
    final double dominance;
    final double anticipationRate;
    final double carryOverRate;
    final double contactShare;
    final double contactRampSeconds;

    PhoneClass(
            String phones,
            double dominance,
            double anticipationRate,
            double carryOverRate,
            double contactShare,
            double contactRampSeconds) {
        this.phones = phones.split(" ");
        this.dominance = dominance;
        this.anticipationRate = anticipationRate;
        this.carryOverRate = carryOverRate;
        this.contactShare = contactShare;
        this.contactRampSeconds = contactRampSeconds;
    }

    /** Whether the class guarantees its viseme in full at the phone centre (b/m/p/em, f/v). */
    boolean guaranteesContact() {
        return contactShare > 0;
    }

    /** The phones of the class as written in the table (empty for {@link #OTHER}). */
    String[] phones() {
        return phones.clone();
    }

    /**
     * The class of an engine phone: case-insensitive, ARPAbet stress digits ignored ({@code AA1} is
     * {@code aa}), unknown phones are {@link #OTHER}.
     */
    static PhoneClass of(String phone) {
        String p = phone.toLowerCase(Locale.ROOT);
        int end = p.length();
        while (end > 0 && Character.isDigit(p.charAt(end - 1))) {
            end--;
        }
        PhoneClass c = BY_PHONE.get(p.substring(0, end));
        return c == null ? OTHER : c;
    }
}
