package org.mobiface.core.anim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.speech.PhoneAlphabet;
import org.mobiface.core.viseme.VisemeSets;

/**
 * The phone-class table: FreeTTS's classes as before, every IPA phone of the viseme tables placed.
 */
class PhoneClassTableTest {
    @Test
    void freettsPhonesKeepTheirClasses() {
        assertArrayEquals(new String[] {"b", "m", "p", "em"}, PhoneClass.BILABIAL.phones());
        assertArrayEquals(new String[] {"f", "v"}, PhoneClass.LABIODENTAL.phones());
        assertEquals(PhoneClass.BILABIAL, PhoneClass.of("M"));
        assertEquals(PhoneClass.OPEN_VOWEL, PhoneClass.of("AA1"));
        assertEquals(PhoneClass.LINGUAL, PhoneClass.of("y"));
        assertEquals(PhoneClass.OTHER, PhoneClass.of("q"));
    }

    @Test
    void ipaBilabialsCloseAndLabiodentalsTouchLikeFreettsPhones() {
        for (String p : List.of("p", "b", "m", "pʰ", "bʰ", "mʲ", "β", "ɸ", "ɓ")) {
            PhoneClass c = PhoneClass.of(p, PhoneAlphabet.IPA);
            assertEquals(PhoneClass.BILABIAL, c, p);
            assertTrue(c.guaranteesContact(), p);
        }
        for (String p : List.of("f", "v", "ʋ", "ɱ")) {
            assertEquals(PhoneClass.LABIODENTAL, PhoneClass.of(p, PhoneAlphabet.IPA), p);
        }
        // The same string, two alphabets: IPA y is a rounded vowel, CMU y a glide.
        assertEquals(PhoneClass.ROUNDED, PhoneClass.of("y", PhoneAlphabet.IPA));
        // A variant without a row of its own goes by its base sound.
        assertEquals(PhoneClass.BILABIAL, PhoneClass.of("pʷ", PhoneAlphabet.IPA));
        assertEquals(PhoneClass.SILENCE, PhoneClass.of("pau", PhoneAlphabet.IPA));
    }

    @Test
    void everyIpaPhoneOfTheVisemeTablesHasAClass() {
        for (String set : VisemeSets.builtinNames()) {
            for (String p : VisemeSets.builtin(set).ipaPhones()) {
                assertNotEquals(
                        PhoneClass.OTHER, PhoneClass.of(p, PhoneAlphabet.IPA), set + " " + p);
            }
        }
    }
}
