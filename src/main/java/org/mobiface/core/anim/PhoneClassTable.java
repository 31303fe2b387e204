package org.mobiface.core.anim;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.text.Normalizer;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.mobiface.core.speech.PhoneAlphabet;

/**
 * Reads {@code phone-classes.txt} (beside this class): which {@link PhoneClass} each phone of each
 * alphabet belongs to. Rows are {@code CLASS ALPHABET PHONE... # why}; a {@code version N} line
 * versions the table. A broken table is a build fault and fails class initialisation with the line.
 *
 * <p>Thread-safe: read once, on first use, immutable after.
 */
final class PhoneClassTable {
    static final String RESOURCE = "phone-classes.txt";

    private PhoneClassTable() {}

    private static final class Holder {
        static final Map<PhoneAlphabet, Map<String, PhoneClass>> BY_PHONE =
                new EnumMap<>(PhoneAlphabet.class);
        static final Map<PhoneAlphabet, Map<PhoneClass, List<String>>> BY_CLASS =
                new EnumMap<>(PhoneAlphabet.class);

        static {
            for (PhoneAlphabet a : PhoneAlphabet.values()) {
                BY_PHONE.put(a, new HashMap<>());
                BY_CLASS.put(a, new EnumMap<>(PhoneClass.class));
            }
            String[] lines = read().split("\n");
            for (int i = 0; i < lines.length; i++) {
                String line = lines[i];
                int hash = line.indexOf(" #");
                String row =
                        (line.startsWith("#") ? "" : hash < 0 ? line : line.substring(0, hash))
                                .trim();
                if (row.isEmpty() || row.startsWith("version ")) {
                    continue;
                }
                String[] t = row.split("\\s+");
                PhoneClass c;
                PhoneAlphabet a;
                try {
                    c = PhoneClass.valueOf(t[0]);
                    a = PhoneAlphabet.valueOf(t[1].toUpperCase(Locale.ROOT));
                } catch (IllegalArgumentException | ArrayIndexOutOfBoundsException e) {
                    throw new IllegalStateException(
                            RESOURCE + ":" + (i + 1) + ": bad row: " + row, e);
                }
                List<String> phones = BY_CLASS.get(a).computeIfAbsent(c, k -> new ArrayList<>());
                for (int k = 2; k < t.length; k++) {
                    String p = normalise(t[k]);
                    if (BY_PHONE.get(a).put(p, c) != null) {
                        throw new IllegalStateException(
                                RESOURCE + ":" + (i + 1) + ": phone " + p + " in two classes");
                    }
                    phones.add(p);
                }
            }
        }

        private static String read() {
            try (InputStream in = PhoneClassTable.class.getResourceAsStream(RESOURCE)) {
                if (in == null) {
                    throw new IllegalStateException("missing resource " + RESOURCE);
                }
                ByteArrayOutputStream out = new ByteArrayOutputStream();
                byte[] buf = new byte[8192];
                for (int n; (n = in.read(buf)) > 0; ) {
                    out.write(buf, 0, n);
                }
                return new String(out.toByteArray(), StandardCharsets.UTF_8).replace("\r", "");
            } catch (IOException e) {
                throw new IllegalStateException("cannot read " + RESOURCE, e);
            }
        }
    }

    /** Lower-case, composed (NFC), as the viseme tables compare phones. */
    private static String normalise(String phone) {
        return Normalizer.normalize(phone.toLowerCase(Locale.ROOT), Normalizer.Form.NFC);
    }

    /** The table's phones of a class in an alphabet, in table order. */
    static String[] phones(PhoneClass c, PhoneAlphabet alphabet) {
        List<String> p = Holder.BY_CLASS.get(alphabet).get(c);
        return p == null ? new String[0] : p.toArray(new String[0]);
    }

    /**
     * The class of a phone. CMU: case-insensitive, stress digits ignored. IPA: an exact row, else
     * the phone without its diacritics ({@link PhoneAlphabet#ipaBase}). Otherwise {@link
     * PhoneClass#OTHER}.
     */
    static PhoneClass classOf(String phone, PhoneAlphabet alphabet) {
        String p = normalise(phone);
        Map<String, PhoneClass> table = Holder.BY_PHONE.get(alphabet);
        if (alphabet == PhoneAlphabet.CMU) {
            int end = p.length();
            while (end > 0 && Character.isDigit(p.charAt(end - 1))) {
                end--;
            }
            p = p.substring(0, end);
        }
        PhoneClass c = table.get(p);
        if (c == null && alphabet == PhoneAlphabet.IPA) {
            c = table.get(normalise(PhoneAlphabet.ipaBase(p)));
        }
        return c == null ? PhoneClass.OTHER : c;
    }
}
