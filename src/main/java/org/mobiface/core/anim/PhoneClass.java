package org.mobiface.core.anim;

import org.mobiface.core.speech.PhoneAlphabet;

/**
 * The articulatory classes of the speech engines' phones with their coarticulation parameters: the
 * data table of {@link CoarticulatedVisemeTrack}. Which phone is in which class is data, the
 * resource {@code phone-classes.txt} beside this class: one commented row per class and alphabet
 * (CMU for FreeTTS, IPA for espeak-ng), so that every language's p, b, m close the lips and f, v
 * touch lip to teeth, and a table change needs no code.
 *
 * <p>Columns here: dominance magnitude α (how strongly the phone insists on its own mouth shape
 * against its neighbours); anticipatory rate θ⁻ and carry-over rate θ⁺ in 1/s (how fast its
 * dominance decays before and after its core: a small θ⁻ means the shape is prepared early); and,
 * for the classes whose contact a viewer checks, the share of the phone held at full contact and
 * the longest ramp into and out of it. The numbers are chosen, not fitted: Cohen &amp; Massaro
 * (1993) give the form, not a table for these phones. docs/animation.md repeats the table.
 *
 * <p>Immutable and thread-safe.
 */
enum PhoneClass {
    // Silence holds the mouth at rest but yields to neighbours in short pauses.
    SILENCE(0.6, 30, 30, 0, 0),
    // Lips must close: the strongest, fastest dominance, and closure is guaranteed over the whole
    // phone (the lips are shut for all of a stop's closure and a nasal's murmur), ramping in and
    // out over at most 60 ms outside it.
    BILABIAL(1.0, 30, 40, 1.0, 0.06),
    // Lower lip to upper teeth for the whole frication: guaranteed over the whole phone.
    LABIODENTAL(1.0, 30, 40, 1.0, 0.06),
    // Lip rounding is prepared early, across the consonants before it: slow anticipatory rate.
    ROUNDED(1.0, 12, 25, 0, 0),
    // Rhotics round the lips a little and are anticipated a little.
    RHOTIC(0.7, 20, 25, 0, 0),
    // Open vowels: the jaw shape carries the syllable.
    OPEN_VOWEL(0.9, 25, 25, 0, 0),
    // Spread and central vowels.
    SPREAD_VOWEL(0.8, 25, 25, 0, 0),
    // Post-alveolars protrude the lips visibly.
    POSTALVEOLAR(0.8, 25, 30, 0, 0),
    // Tongue between the teeth is visible, the lips are free.
    DENTAL(0.7, 30, 30, 0, 0),
    // Tongue sounds behind the lips: weak dominance lets the neighbouring vowels shape the mouth.
    LINGUAL(0.45, 35, 35, 0, 0),
    // /h/ has no mouth shape of its own: it takes the next vowel's.
    GLOTTAL(0.2, 40, 40, 0, 0),
    // Any phone not in the table: middling values, no constraint.
    OTHER(0.6, 30, 30, 0, 0);

    final double dominance;
    final double anticipationRate;
    final double carryOverRate;
    final double contactShare;
    final double contactRampSeconds;

    PhoneClass(
            double dominance,
            double anticipationRate,
            double carryOverRate,
            double contactShare,
            double contactRampSeconds) {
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

    /** The CMU phones of the class as the table lists them (empty for {@link #OTHER}). */
    String[] phones() {
        return PhoneClassTable.phones(this, PhoneAlphabet.CMU);
    }

    /**
     * The class of a FreeTTS (CMU) phone: case-insensitive, ARPAbet stress digits ignored ({@code
     * AA1} is {@code aa}), unknown phones are {@link #OTHER}.
     */
    static PhoneClass of(String phone) {
        return of(phone, PhoneAlphabet.CMU);
    }

    /**
     * The class of a phone in {@code alphabet}; an IPA phone without a row of its own is looked up
     * without its diacritics (length, nasality, palatalisation ...), unknown phones are {@link
     * #OTHER}.
     */
    static PhoneClass of(String phone, PhoneAlphabet alphabet) {
        return PhoneClassTable.classOf(phone, alphabet);
    }
}
