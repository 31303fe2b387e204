package org.mobiface.core.script;

import java.io.IOException;
import java.io.StringReader;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParserFactory;
import org.mobiface.core.InvalidInputException;
import org.xml.sax.Attributes;
import org.xml.sax.InputSource;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXNotRecognizedException;
import org.xml.sax.SAXNotSupportedException;
import org.xml.sax.SAXParseException;
import org.xml.sax.XMLReader;
import org.xml.sax.ext.DefaultHandler2;

/**
 * Turns the markup of a script into its items with the SAX parser of {@code javax.xml} (which an
 * Android app has too). One instance reads one document.
 *
 * <p>Safety does not rest on the parser: it is asked to refuse DOCTYPEs, external entities and
 * external DTDs and to process securely, but a parser that ignores one of those requests (some
 * Android parsers support none) still cannot get past {@link #startDTD} and {@link #resolveEntity},
 * which refuse unconditionally. Without a DTD no entity other than the five predefined ones can
 * exist, so neither an external file nor an entity bomb can be reached.
 *
 * <p>Text is gathered as the parser reports it and becomes an item when the emotion or intensity in
 * force changes, at a break or mark, and at the end; whitespace-only stretches between elements
 * only separate words. Positions come from the raw text, not from the parser's locator alone: the
 * locator tells where an event ends (and parsers disagree by a character about character events),
 * so element positions are found by going back to the tag's {@code <} and text positions by
 * skipping forward to the first visible character after the previous tag.
 *
 * <p>Not thread-safe; {@link #read} makes a new instance per document.
 */
final class MarkupReader extends DefaultHandler2 {
    private static final String SSML_NAMESPACE = "http://www.w3.org/2001/10/synthesis";
    private static final String XSI_NAMESPACE = "http://www.w3.org/2001/XMLSchema-instance";
    private static final String EMOTIONML_NAMESPACE = "http://www.w3.org/2009/10/emotionml";
    private static final String BIG_SIX_VOCABULARY = "http://www.w3.org/TR/emotion-voc/xml#big6";

    /** A number from 0 up, without sign, exponent, hex or NaN (which Double.parseDouble allows). */
    private static final Pattern NUMBER = Pattern.compile("[0-9]+(\\.[0-9]*)?|\\.[0-9]+");

    private static final Pattern TIME = Pattern.compile("([0-9]+(?:\\.[0-9]*)?|\\.[0-9]+)(ms|s)");
    private static final Pattern LANGUAGE_TAG =
            Pattern.compile("[A-Za-z]{1,8}(-[A-Za-z0-9]{1,8})*");

    /**
     * SSML break strengths and the pause each stands for, in seconds. SSML leaves the lengths to
     * the processor; these follow the usual reading of none (no pause), weak (a comma), medium,
     * strong (a sentence end) and x-strong (a paragraph end).
     */
    private static final String[] STRENGTH_NAMES = {
        "none", "x-weak", "weak", "medium", "strong", "x-strong"
    };

    private static final double[] STRENGTH_SECONDS = {0.0, 0.1, 0.25, 0.5, 0.75, 1.0};

    /** A {@code <break/>} with neither time nor strength is a medium break, as in SSML. */
    private static final double DEFAULT_BREAK_SECONDS = 0.5;

    private static final String CONTENT_ELEMENTS =
            "an emotion (<anger>, <disgust>, <fear>, <joy>, <neutral>, <sadness>, <surprise>),"
                    + " <emotion>, <lang>, <break> or <mark>";

    private final String source;
    private final SourceText src;
    private final int rootOffset;
    private Locator locator;

    /** True when the locator reports the {@code <} of a tag rather than the end of the tag. */
    private boolean locatorAtTagStart;

    /**
     * The open elements, innermost last, in parallel arrays sized for MAX_DEPTH; a null emotion
     * marks an element that must stay empty (break, mark).
     */
    private final String[] openNames = new String[ScriptParser.MAX_DEPTH];

    private final Emotion[] openEmotions = new Emotion[ScriptParser.MAX_DEPTH];
    private final double[] openIntensities = new double[ScriptParser.MAX_DEPTH];

    /** The {@code xml:lang} in force in each open element (inherited), or null. */
    private final String[] openLanguages = new String[ScriptParser.MAX_DEPTH];

    private int depth;
    private boolean rootClosed;
    private int rootEnd;

    /** The offset just after the last tag seen: where the text reported next begins. */
    private int afterLastTag;

    /** The text item being gathered, or null. */
    private StringBuilder raw;

    private Emotion rawEmotion;
    private double rawIntensity;
    private String rawLanguage;
    private int rawOffset;

    /** Whitespace-only text was seen since the last word of {@link #raw}. */
    private boolean gap;

    private final List<ScriptItem> items = new ArrayList<>();
    private final Map<String, Integer> markOffsets = new HashMap<>();
    private double totalBreakSeconds;

    private MarkupReader(String source, SourceText src, int rootOffset) {
        this.source = source;
        this.src = src;
        this.rootOffset = rootOffset;
    }

    /**
     * Reads the markup of {@code src}.
     *
     * @param rootOffset the offset of the root element's {@code <}
     * @param factory a fresh factory; the reader asks it for every safety feature it knows
     */
    static List<ScriptItem> read(
            String source, SourceText src, int rootOffset, SAXParserFactory factory) {
        MarkupReader handler = new MarkupReader(source, src, rootOffset);
        XMLReader reader = newReader(factory);
        reader.setContentHandler(handler);
        reader.setErrorHandler(handler);
        reader.setEntityResolver(handler);
        reader.setDTDHandler(handler);
        try {
            reader.setProperty("http://xml.org/sax/properties/lexical-handler", handler);
        } catch (SAXNotRecognizedException | SAXNotSupportedException e) {
            // No lexical events: startDTD is not called, but resolveEntity and the prolog check
            // of ScriptParser still keep DTDs out.
        }
        try {
            reader.parse(new InputSource(new StringReader(src.text())));
        } catch (Refusal e) {
            throw e.error;
        } catch (SAXParseException e) {
            throw handler.malformed(e);
        } catch (SAXException e) {
            if (e.getException() instanceof Refusal r) {
                throw r.error;
            }
            throw InvalidInputException.of(source, "malformed XML: " + e.getMessage()).withCause(e);
        } catch (IOException e) {
            throw new IllegalStateException("reading a string failed", e);
        }
        handler.endText();
        return handler.items;
    }

    private static XMLReader newReader(SAXParserFactory factory) {
        factory.setNamespaceAware(false);
        factory.setValidating(false);
        try {
            factory.setXIncludeAware(false);
        } catch (UnsupportedOperationException e) {
            // A parser without XInclude does not include anything either.
        }
        request(factory, "http://javax.xml.XMLConstants/feature/secure-processing", true);
        request(factory, "http://apache.org/xml/features/disallow-doctype-decl", true);
        request(factory, "http://xml.org/sax/features/external-general-entities", false);
        request(factory, "http://xml.org/sax/features/external-parameter-entities", false);
        request(factory, "http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
        XMLReader reader;
        try {
            reader = factory.newSAXParser().getXMLReader();
        } catch (ParserConfigurationException | SAXException e) {
            throw new IllegalStateException("no usable SAX parser", e);
        }
        request(reader, "http://javax.xml.XMLConstants/property/accessExternalDTD", "");
        request(reader, "http://javax.xml.XMLConstants/property/accessExternalSchema", "");
        // The JDK's parser writes its messages in the default locale; English keeps them stable.
        request(reader, "http://apache.org/xml/properties/locale", Locale.ENGLISH);
        return reader;
    }

    /** Asks for a feature; a parser that does not know it is protected by the handler instead. */
    private static void request(SAXParserFactory factory, String feature, boolean value) {
        try {
            factory.setFeature(feature, value);
        } catch (ParserConfigurationException
                | SAXNotRecognizedException
                | SAXNotSupportedException e) {
            // Tolerated: see the class comment.
        }
    }

    private static void request(XMLReader reader, String property, Object value) {
        try {
            reader.setProperty(property, value);
        } catch (SAXNotRecognizedException | SAXNotSupportedException e) {
            // Tolerated: see the class comment.
        }
    }

    // ---- the refusals that do not depend on the parser's features ----

    @Override
    public void startDTD(String name, String publicId, String systemId) throws SAXException {
        throw refuse(positionOfLocator(), "a DOCTYPE is not allowed: scripts take no DTD");
    }

    @Override
    public InputSource resolveEntity(String name, String publicId, String baseUri, String systemId)
            throws SAXException {
        throw refuse(
                positionOfLocator(), "external entities are not allowed: scripts read no files");
    }

    @Override
    public InputSource resolveEntity(String publicId, String systemId) throws SAXException {
        return resolveEntity(null, publicId, null, systemId);
    }

    @Override
    public InputSource getExternalSubset(String name, String baseUri) throws SAXException {
        throw refuse(positionOfLocator(), "a DOCTYPE is not allowed: scripts take no DTD");
    }

    @Override
    public void startEntity(String name) throws SAXException {
        // Beyond the five predefined entities (which a parser may or may not report) only
        // DTD-declared entities or the external subset "[dtd]" show up here, and no DTD gets this
        // far; refusing keeps it that way for a parser that let one through.
        switch (name) {
            case "amp", "lt", "gt", "apos", "quot" -> {}
            default -> throw refuse(positionOfLocator(), "entity " + name + " is not allowed");
        }
    }

    @Override
    public void fatalError(SAXParseException e) throws SAXException {
        throw e;
    }

    @Override
    public void error(SAXParseException e) throws SAXException {
        throw e;
    }

    @Override
    public void warning(SAXParseException e) {
        // Warnings do not stop a parse and say nothing a user must fix.
    }

    // ---- content ----

    @Override
    public void setDocumentLocator(Locator locator) {
        this.locator = locator;
    }

    @Override
    public void startElement(String uri, String localName, String name, Attributes attributes)
            throws SAXException {
        int tagStart = tagStart(depth == 0);
        afterLastTag = tagStart < 0 ? afterLastTag : src.tagEnd(tagStart);
        if (depth > 0 && openEmotions[depth - 1] == null) {
            throw refuse(
                    tagStart,
                    "<" + openNames[depth - 1] + "> must be empty, but holds <" + name + ">");
        }
        if (depth == ScriptParser.MAX_DEPTH) {
            throw refuse(
                    tagStart,
                    "elements are nested more than "
                            + ScriptParser.MAX_DEPTH
                            + " deep (the root counts as one)");
        }
        if (depth == 0) {
            startRoot(tagStart, name, attributes);
            push(name, Emotion.NEUTRAL, 1.0, language(tagStart, name, attributes));
            return;
        }
        Emotion emotion = Emotion.fromName(name);
        if (emotion != null) {
            checkAttributes(tagStart, name, attributes, "intensity", "xml:lang");
            push(
                    name,
                    emotion,
                    intensity(tagStart, name, attributes),
                    language(tagStart, name, attributes));
            return;
        }
        switch (name) {
            case "emotion" -> {
                checkAttributes(
                        tagStart,
                        name,
                        attributes,
                        "category",
                        "intensity",
                        "category-set",
                        "xmlns",
                        "xml:lang");
                requireValue(tagStart, name, attributes, "xmlns", EMOTIONML_NAMESPACE);
                requireValue(tagStart, name, attributes, "category-set", BIG_SIX_VOCABULARY);
                push(
                        name,
                        category(tagStart, attributes),
                        intensity(tagStart, name, attributes),
                        language(tagStart, name, attributes));
            }
            case "lang" -> {
                // SSML 1.1's <lang>: a change of language only; the emotion in force goes on.
                checkAttributes(tagStart, name, attributes, "xml:lang");
                if (attributes.getValue("xml:lang") == null) {
                    throw refuse(tagStart, "<lang> needs xml:lang, such as <lang xml:lang=\"de\">");
                }
                push(
                        name,
                        openEmotions[depth - 1],
                        openIntensities[depth - 1],
                        language(tagStart, name, attributes));
            }
            case "break" -> {
                checkAttributes(tagStart, name, attributes, "time", "strength");
                double seconds = breakSeconds(tagStart, attributes);
                endText();
                items.add(new ScriptBreak(seconds, src.line(tagStart), src.column(tagStart)));
                push(name, null, 0, null);
            }
            case "mark" -> {
                checkAttributes(tagStart, name, attributes, "name");
                String markName = markName(tagStart, attributes);
                endText();
                items.add(new ScriptMark(markName, src.line(tagStart), src.column(tagStart)));
                push(name, null, 0, null);
            }
            case "speech", "speak" ->
                    throw refuse(tagStart, "<" + name + "> may only be the root element");
            default ->
                    throw refuse(
                            tagStart,
                            "unknown element <" + name + ">: expected " + CONTENT_ELEMENTS);
        }
    }

    private void startRoot(int tagStart, String name, Attributes attributes) throws SAXException {
        switch (name) {
            case "speech" -> checkAttributes(tagStart, name, attributes, "xml:lang");
            case "speak" -> {
                checkAttributes(
                        tagStart,
                        name,
                        attributes,
                        "version",
                        "xmlns",
                        "xml:lang",
                        "xmlns:xsi",
                        "xsi:schemaLocation");
                String version = attributes.getValue("version");
                if (version != null && !version.equals("1.0") && !version.equals("1.1")) {
                    throw refuse(
                            tagStart,
                            "<speak version="
                                    + quote(version)
                                    + ">: the version must be 1.0 or 1.1");
                }
                requireValue(tagStart, name, attributes, "xmlns", SSML_NAMESPACE);
                requireValue(tagStart, name, attributes, "xmlns:xsi", XSI_NAMESPACE);
            }
            default ->
                    throw refuse(
                            tagStart,
                            "the root element must be <speech> (the paper's markup) or <speak>"
                                    + " (SSML), not <"
                                    + name
                                    + ">");
        }
    }

    @Override
    public void endElement(String uri, String localName, String name) {
        int tagStart = tagStart(false);
        afterLastTag = tagStart < 0 ? afterLastTag : src.tagEnd(tagStart);
        depth--;
        if (depth == 0) {
            rootClosed = true;
            rootEnd = afterLastTag;
        }
    }

    @Override
    public void characters(char[] ch, int start, int length) throws SAXException {
        boolean words = false;
        for (int i = start; i < start + length; i++) {
            if (!SourceText.isSpace(ch[i])) {
                words = true;
                break;
            }
        }
        Emotion emotion = openEmotions[depth - 1];
        if (emotion == null) {
            if (words) {
                throw refuse(
                        src.skipSpaceAndMarkup(afterLastTag),
                        "<" + openNames[depth - 1] + "> must be empty, but holds text");
            }
            return;
        }
        if (!words) {
            gap |= raw != null;
            return;
        }
        double intensity = openIntensities[depth - 1];
        String language = openLanguages[depth - 1];
        if (raw != null
                && rawEmotion == emotion
                && Double.compare(rawIntensity, intensity) == 0
                && java.util.Objects.equals(rawLanguage, language)) {
            if (gap) {
                raw.append(' ');
            }
        } else {
            endText();
            raw = new StringBuilder();
            rawEmotion = emotion;
            rawIntensity = intensity;
            rawLanguage = language;
            // Nothing but whitespace and markup was reported since the last tag (else that
            // text would have started this item), so the first word is the first visible
            // character after it.
            rawOffset = src.skipSpaceAndMarkup(afterLastTag);
        }
        raw.append(ch, start, length);
        gap = false;
    }

    /** Ends the text item being gathered, if any. */
    private void endText() {
        if (raw != null) {
            String text = ScriptParser.collapse(raw);
            items.add(
                    new ScriptText(
                            text,
                            rawEmotion,
                            rawIntensity,
                            rawLanguage,
                            src.line(rawOffset),
                            src.column(rawOffset),
                            rawOffset));
            raw = null;
        }
        gap = false;
    }

    /**
     * @param language the element's own xml:lang, or null to inherit the parent's
     */
    private void push(String name, Emotion emotion, double intensity, String language) {
        openNames[depth] = name;
        openEmotions[depth] = emotion;
        openIntensities[depth] = intensity;
        openLanguages[depth] =
                language != null ? language : depth == 0 ? null : openLanguages[depth - 1];
        depth++;
    }

    /** The element's xml:lang, checked to be a language tag, or null when it has none. */
    private String language(int tagStart, String element, Attributes attributes)
            throws SAXException {
        String lang = attributes.getValue("xml:lang");
        if (lang != null && !LANGUAGE_TAG.matcher(lang).matches()) {
            throw refuse(
                    tagStart,
                    "<"
                            + element
                            + " xml:lang="
                            + quote(lang)
                            + ">: expected a language tag such as en, de or pt-BR");
        }
        return lang;
    }

    // ---- attribute values ----

    private void checkAttributes(
            int tagStart, String element, Attributes attributes, String... allowed)
            throws SAXException {
        for (int i = 0; i < attributes.getLength(); i++) {
            String name = attributes.getQName(i);
            boolean known = false;
            for (String a : allowed) {
                known |= a.equals(name);
            }
            if (!known) {
                throw refuse(
                        tagStart,
                        "<"
                                + element
                                + "> has no attribute \""
                                + name
                                + "\" ("
                                + (allowed.length == 0
                                        ? "it takes none"
                                        : "it takes " + String.join(", ", allowed))
                                + ")");
            }
        }
    }

    private void requireValue(
            int tagStart, String element, Attributes attributes, String name, String expected)
            throws SAXException {
        String value = attributes.getValue(name);
        if (value != null && !value.equals(expected)) {
            throw refuse(
                    tagStart,
                    "<"
                            + element
                            + " "
                            + name
                            + "="
                            + quote(value)
                            + ">: expected \""
                            + expected
                            + "\"");
        }
    }

    private double intensity(int tagStart, String element, Attributes attributes)
            throws SAXException {
        String value = attributes.getValue("intensity");
        if (value == null) {
            return 1.0;
        }
        String v = value.trim();
        if (NUMBER.matcher(v).matches()) {
            double d = Double.parseDouble(v);
            if (d <= 1.0) {
                return d;
            }
        }
        throw refuse(
                tagStart,
                "<"
                        + element
                        + " intensity="
                        + quote(value)
                        + ">: the intensity must be a number from 0 to 1, such as 0.5");
    }

    private Emotion category(int tagStart, Attributes attributes) throws SAXException {
        String value = attributes.getValue("category");
        if (value == null) {
            throw refuse(
                    tagStart, "<emotion> needs a category, such as <emotion category=\"joy\">");
        }
        Emotion emotion = value.equals("happiness") ? Emotion.JOY : Emotion.fromName(value);
        if (emotion == null) {
            throw refuse(
                    tagStart,
                    "<emotion category="
                            + quote(value)
                            + ">: unknown category; expected anger, disgust, fear, happiness"
                            + " (joy), joy, neutral, sadness or surprise");
        }
        return emotion;
    }

    private double breakSeconds(int tagStart, Attributes attributes) throws SAXException {
        String time = attributes.getValue("time");
        String strength = attributes.getValue("strength");
        double seconds = DEFAULT_BREAK_SECONDS;
        if (strength != null) {
            int i = 0;
            while (i < STRENGTH_NAMES.length && !STRENGTH_NAMES[i].equals(strength.trim())) {
                i++;
            }
            if (i == STRENGTH_NAMES.length) {
                throw refuse(
                        tagStart,
                        "<break strength="
                                + quote(strength)
                                + ">: expected none, x-weak, weak, medium, strong or x-strong");
            }
            seconds = STRENGTH_SECONDS[i];
        }
        if (time != null) {
            // SSML: when both are given, the time wins.
            Matcher m = TIME.matcher(time.trim());
            if (!m.matches()) {
                throw refuse(
                        tagStart,
                        "<break time="
                                + quote(time)
                                + ">: expected a length such as 300ms or 0.5s");
            }
            double number = Double.parseDouble(m.group(1));
            seconds = m.group(2).equals("ms") ? number / 1000.0 : number;
            if (!(seconds <= ScriptParser.MAX_BREAK_SECONDS)) {
                throw refuse(
                        tagStart,
                        "<break time="
                                + quote(time)
                                + ">: a break may last at most "
                                + (int) ScriptParser.MAX_BREAK_SECONDS
                                + "s");
            }
        }
        totalBreakSeconds += seconds;
        if (totalBreakSeconds > ScriptParser.MAX_TOTAL_BREAK_SECONDS) {
            throw refuse(
                    tagStart,
                    "the breaks add up to more than "
                            + (int) ScriptParser.MAX_TOTAL_BREAK_SECONDS
                            + "s of silence");
        }
        return seconds;
    }

    private String markName(int tagStart, Attributes attributes) throws SAXException {
        String value = attributes.getValue("name");
        if (value == null) {
            throw refuse(tagStart, "<mark> needs a name, such as <mark name=\"here\"/>");
        }
        String name = value.trim();
        if (name.isEmpty()) {
            throw refuse(tagStart, "<mark name=" + quote(value) + ">: the name is empty");
        }
        if (name.length() > ScriptParser.MAX_MARK_NAME_LENGTH) {
            throw refuse(
                    tagStart,
                    "<mark name="
                            + quote(value)
                            + ">: the name is longer than "
                            + ScriptParser.MAX_MARK_NAME_LENGTH
                            + " characters");
        }
        for (int i = 0; i < name.length(); i++) {
            if (SourceText.isSpace(name.charAt(i))) {
                throw refuse(
                        tagStart,
                        "<mark name=" + quote(value) + ">: the name must not contain spaces");
            }
        }
        Integer first = markOffsets.putIfAbsent(name, tagStart);
        if (first != null) {
            throw refuse(
                    tagStart,
                    "<mark name="
                            + quote(value)
                            + ">: the name is already used at "
                            + src.line(first)
                            + ":"
                            + src.column(first));
        }
        return name;
    }

    private static String quote(String value) {
        String v = value.length() > 40 ? value.substring(0, 40) + "..." : value;
        return "\"" + v + "\"";
    }

    // ---- positions and errors ----

    /** The offset the locator points at, or -1 if there is no locator. */
    private int positionOfLocator() {
        if (locator == null) {
            return -1;
        }
        return src.offset(locator.getLineNumber(), locator.getColumnNumber());
    }

    /**
     * The offset of the {@code <} of the tag just reported. The JDK's parser places its locator
     * after the tag's {@code >}; a parser that places it on the {@code <} is recognised at the
     * root, whose {@code <} the prolog check found.
     */
    private int tagStart(boolean root) {
        int at = positionOfLocator();
        if (at < 0) {
            return root ? rootOffset : -1;
        }
        if (root) {
            locatorAtTagStart = at == rootOffset;
        }
        if (locatorAtTagStart) {
            return at;
        }
        int start = src.text().lastIndexOf('<', at - 1);
        return start < 0 ? at : start;
    }

    private Refusal refuse(int offset, String reason) {
        if (offset < 0) {
            return new Refusal(InvalidInputException.of(source, reason));
        }
        return new Refusal(
                InvalidInputException.at(source, src.line(offset), src.column(offset), reason));
    }

    private InvalidInputException malformed(SAXParseException e) {
        if (rootClosed) {
            int at = src.skipSpaceAndMarkup(rootEnd);
            return InvalidInputException.at(
                            source,
                            src.line(at),
                            src.column(at),
                            "text outside the root element: only comments may follow </"
                                    + openNames[0]
                                    + ">")
                    .withCause(e);
        }
        return InvalidInputException.at(
                        source,
                        e.getLineNumber(),
                        e.getColumnNumber(),
                        "malformed XML: " + e.getMessage())
                .withCause(e);
    }

    /** Carries a user error through the parser, which only lets SAXExceptions out. */
    private static final class Refusal extends SAXException {
        private static final long serialVersionUID = 1L;
        private final transient InvalidInputException error;

        Refusal(InvalidInputException error) {
            super(error.getMessage());
            this.error = error;
        }
    }
}
