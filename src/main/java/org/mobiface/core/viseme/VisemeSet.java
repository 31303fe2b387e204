package org.mobiface.core.viseme;

import java.text.Normalizer;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.mobiface.core.speech.PhoneAlphabet;

/**
 * A named, versioned set of visemes (mouth shapes) and the many-to-one map from the speech engine's
 * phones to them, as read from a table file (format: docs/visemes.md).
 *
 * <p>Phones are matched case-insensitively: the table's phones and the phones asked for are
 * lower-cased ({@link Locale#ROOT}) first, so FreeTTS's lower-case CMU phones and an upper-case
 * ARPAbet transcription find the same row. Viseme and morph-target names are case-sensitive
 * (Oculus's {@code E} and {@code aa} are names, not spellings).
 *
 * <p>Every viseme drives one morph target of a face model ({@link #targetName}); for facegen16 the
 * target names are the viseme names themselves ({@code neutral}, {@code viseme1} .. {@code
 * viseme16}, DESIGN.md).
 *
 * <p>Immutable and thread-safe. Built only by {@link VisemeSets}.
 */
public final class VisemeSet {
    private final String name;
    private final int version;
    private final String silence;
    private final List<String> visemes;
    private final Map<String, String> targetByViseme;
    private final Map<String, String> visemeByPhone;
    private final Set<String> phones;
    private final Map<String, String> visemeByIpa;
    private final int ipaVersion;

    /**
     * @param targetByViseme every viseme, in table order, with its morph target; must hold {@code
     *     silence}
     * @param visemeByPhone lower-case phones, in table order, each with a viseme of the set
     */
    VisemeSet(
            String name,
            int version,
            String silence,
            Map<String, String> targetByViseme,
            Map<String, String> visemeByPhone,
            Map<String, String> visemeByIpa,
            int ipaVersion) {
        this.name = Objects.requireNonNull(name, "name");
        this.version = version;
        this.silence = Objects.requireNonNull(silence, "silence");
        if (!targetByViseme.containsKey(silence)) {
            throw new IllegalArgumentException("silence '" + silence + "' is not a viseme");
        }
        List<String> order = new ArrayList<>(targetByViseme.size());
        order.add(silence);
        for (String v : targetByViseme.keySet()) {
            if (!v.equals(silence)) {
                order.add(v);
            }
        }
        List<Map.Entry<String, String>> rows = new ArrayList<>(visemeByPhone.entrySet());
        rows.addAll(visemeByIpa.entrySet());
        for (Map.Entry<String, String> e : rows) {
            if (!targetByViseme.containsKey(e.getValue())) {
                throw new IllegalArgumentException(
                        "phone '" + e.getKey() + "' maps to unknown viseme '" + e.getValue() + "'");
            }
        }
        this.visemes = Collections.unmodifiableList(order);
        this.targetByViseme = Collections.unmodifiableMap(new LinkedHashMap<>(targetByViseme));
        this.visemeByPhone = Collections.unmodifiableMap(new LinkedHashMap<>(visemeByPhone));
        this.phones = Collections.unmodifiableSet(new LinkedHashSet<>(visemeByPhone.keySet()));
        this.visemeByIpa = Collections.unmodifiableMap(new LinkedHashMap<>(visemeByIpa));
        this.ipaVersion = ipaVersion;
    }

    /**
     * This set with the IPA rows of {@code ipa}, a table of the same set (same name, visemes and
     * targets) that holds {@code ipa} rows: how a builtin set gets its IPA table.
     *
     * @throws IllegalArgumentException if {@code ipa} is not a table of this set
     */
    VisemeSet withIpaRows(VisemeSet ipa) {
        if (!ipa.name.equals(name)
                || !ipa.silence.equals(silence)
                || !ipa.targetByViseme.equals(targetByViseme)) {
            throw new IllegalArgumentException(
                    "IPA table " + ipa.name + " does not declare the visemes of " + name);
        }
        return new VisemeSet(
                name,
                version,
                silence,
                targetByViseme,
                visemeByPhone,
                ipa.visemeByIpa,
                ipa.version);
    }

    /** The version of the IPA rows (their own table's), or 0 when the set has none. */
    public int ipaVersion() {
        return ipaVersion;
    }

    /** The IPA phones with a row, lower-case, in table order. */
    public Set<String> ipaPhones() {
        return Collections.unmodifiableSet(visemeByIpa.keySet());
    }

    /**
     * The viseme of a phone written in {@code alphabet}: CMU phones by the {@code map} rows, IPA
     * phones by the {@code ipa} rows (a phone without its own row by the row of its base form,
     * {@link PhoneAlphabet#ipaBase}: {@code ɛ̃ː} as {@code ɛ}).
     *
     * @throws IllegalArgumentException if the set has no row for the phone in that alphabet
     */
    public String visemeOf(String phone, PhoneAlphabet alphabet) {
        if (alphabet == PhoneAlphabet.CMU) {
            return visemeOf(phone);
        }
        String v = phone == null ? null : visemeByIpa.get(normalise(phone));
        if (v == null && phone != null) {
            v = visemeByIpa.get(normalise(PhoneAlphabet.ipaBase(phone)));
        }
        if (v == null) {
            throw new IllegalArgumentException(
                    "viseme set " + name + " has no IPA row for phone '" + phone + "'");
        }
        return v;
    }

    /**
     * Whether {@link #visemeOf(String, PhoneAlphabet)} answers for the phone: a row of its own or,
     * for IPA, a row for its base form.
     */
    public boolean maps(String phone, PhoneAlphabet alphabet) {
        try {
            visemeOf(phone, alphabet);
            return true;
        } catch (IllegalArgumentException e) {
            return false;
        }
    }

    /** Whether the set has a row of its own for the phone in {@code alphabet}. */
    public boolean covers(String phone, PhoneAlphabet alphabet) {
        if (alphabet == PhoneAlphabet.CMU) {
            return covers(phone);
        }
        return phone != null && visemeByIpa.containsKey(normalise(phone));
    }

    /** Of the given phones in {@code alphabet}, those without a row (in order, once each). */
    public List<String> uncovered(Collection<String> phonesToCheck, PhoneAlphabet alphabet) {
        Set<String> missing = new LinkedHashSet<>();
        for (String p : phonesToCheck) {
            if (!covers(p, alphabet)) {
                missing.add(p);
            }
        }
        return Collections.unmodifiableList(new ArrayList<>(missing));
    }

    /** The set's name, e.g. {@code facegen16}. */
    public String name() {
        return name;
    }

    /** The table's version: a changed row means a new version. */
    public int version() {
        return version;
    }

    /** The viseme shown when nothing is said (facegen16: {@code neutral}). */
    public String silence() {
        return silence;
    }

    /** All viseme names: the silence viseme first, then the others in table order. */
    public List<String> visemes() {
        return visemes;
    }

    /**
     * The viseme of a phone.
     *
     * @throws IllegalArgumentException if the set has no row for the phone
     */
    public String visemeOf(String phone) {
        String v = phone == null ? null : visemeByPhone.get(normalise(phone));
        if (v == null) {
            throw new IllegalArgumentException(
                    "viseme set " + name + " has no row for phone '" + phone + "'");
        }
        return v;
    }

    /** Whether the set has a row for the phone (compared case-insensitively). */
    public boolean covers(String phone) {
        return phone != null && visemeByPhone.containsKey(normalise(phone));
    }

    /** The phones with a row, lower-case, in table order. */
    public Set<String> phones() {
        return phones;
    }

    /**
     * Of the given phones, those the set has no row for, in the order given (duplicates kept once).
     * Lets a caller refuse a user's table up front, naming every phone its engine can emit that the
     * table forgot.
     */
    public List<String> uncovered(Collection<String> phonesToCheck) {
        Set<String> missing = new LinkedHashSet<>();
        for (String p : phonesToCheck) {
            if (!covers(p)) {
                missing.add(p);
            }
        }
        return Collections.unmodifiableList(new ArrayList<>(missing));
    }

    /**
     * The morph target a viseme drives (facegen16: the viseme's own name; silence drives {@code
     * neutral}, the base mesh).
     *
     * @throws IllegalArgumentException if the viseme is not in the set
     */
    public String targetName(String viseme) {
        String t = viseme == null ? null : targetByViseme.get(viseme);
        if (t == null) {
            throw new IllegalArgumentException(
                    "viseme set " + name + " has no viseme '" + viseme + "'");
        }
        return t;
    }

    /** {@code name@version}, as a timeline records it. */
    @Override
    public String toString() {
        return name + "@" + version;
    }

    /**
     * Lower-case and in Unicode's composed form (NFC): espeak-ng writes some IPA phones decomposed
     * ({@code o} + combining tilde) where a table may hold the precomposed {@code õ}.
     */
    static String normalise(String phone) {
        return Normalizer.normalize(phone.toLowerCase(Locale.ROOT), Normalizer.Form.NFC);
    }
}
