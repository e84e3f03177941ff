package org.robustroute.graph.config;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonStreamContext;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.robustroute.graph.DataException;

/**
 * Turns the bytes of a YAML config file into a Jackson tree and the line of every key, refusing with one line
 * what is not a config file: binary or non-UTF-8 bytes, YAML syntax errors (line and column), duplicate keys and
 * non-finite numbers such as {@code .nan} (naming the field). Used by {@link ConfigNode#parse}.
 */
final class ConfigText {
    /** Config files are a few kilobytes; anything this large is not one. */
    static final int MAX_BYTES = 4 << 20;
    private static final YAMLFactory FACTORY = new YAMLFactory();
    private static final Pattern MARK = Pattern.compile("in '[^']*', line (\\d+), column (\\d+)");
    private static final ObjectMapper YAML = new ObjectMapper(FACTORY)
            .enable(DeserializationFeature.FAIL_ON_READING_DUP_TREE_KEY);

    /** The parsed document: its root and the line of each key, by JSON pointer ("/friction/mud"). */
    record Parsed(JsonNode root, Map<String, Integer> lines) {
    }

    private ConfigText() {
    }

    static Parsed parse(InputStream in, String file) {
        byte[] bytes;
        try (in) {
            bytes = in.readNBytes(MAX_BYTES + 1);
        } catch (IOException e) {
            throw new DataException(file + ": cannot read: " + e.getMessage(), e);
        }
        if (bytes.length > MAX_BYTES) {
            throw new DataException(file + ": more than " + (MAX_BYTES >> 20) + " MB, too large for a config file;"
                    + " give a YAML config file");
        }
        String text = decode(bytes, file);
        Map<String, Integer> lines = lines(text, file);
        try {
            return new Parsed(YAML.readTree(text), lines);
        } catch (JsonProcessingException e) {
            // the line pass has read the same text, so this is a case it does not know; still one line
            throw syntax(file, e);
        }
    }

    /** Strict UTF-8 (a leading byte order mark is dropped); a NUL byte marks a binary file. */
    private static String decode(byte[] bytes, String file) {
        for (int i = 0; i < bytes.length; i++) {
            if (bytes[i] == 0) {
                throw new DataException(file + ": is a binary file (byte 0x00 at offset " + i + "), not YAML text;"
                        + " give a UTF-8 YAML config file");
            }
        }
        CharsetDecoder dec = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer buf = ByteBuffer.wrap(bytes);
        try {
            String s = dec.decode(buf).toString();
            return s.startsWith("\uFEFF") ? s.substring(1) : s;
        } catch (CharacterCodingException e) {
            int at = buf.position();
            int line = 1;
            for (int i = 0; i < at && i < bytes.length; i++) {
                if (bytes[i] == '\n') {
                    line++;
                }
            }
            String b = at < bytes.length ? String.format(Locale.ROOT, "byte 0x%02X", bytes[at] & 0xFF) : "the end";
            throw new DataException(file + ": is not UTF-8 text (" + b + " at line " + line + ", offset " + at
                    + "); save it as UTF-8");
        }
    }

    /** Streams the tokens once to record the line of each key and to find duplicates and syntax errors. */
    private static Map<String, Integer> lines(String text, String file) {
        Map<String, Integer> lines = new HashMap<>();
        try (JsonParser p = FACTORY.createParser(text)) {
            try {
                for (JsonToken t = p.nextToken(); t != null; t = p.nextToken()) {
                    if (t.isNumeric()) {
                        p.getNumberValue();  // numbers are decoded lazily; decode here, where the field is known
                    } else if (t == JsonToken.FIELD_NAME) {
                        JsonStreamContext ctx = p.getParsingContext();
                        int line = p.currentTokenLocation().getLineNr();
                        Integer first = lines.putIfAbsent(ctx.pathAsPointer().toString(), line);
                        if (first != null) {
                            throw new DataException(file + ": duplicate field '" + dotted(ctx) + "' at line " + line
                                    + " (first given at line " + first + "); give each field once");
                        }
                    }
                }
            } catch (JsonProcessingException e) {
                String msg = e.getOriginalMessage();
                if (msg != null && msg.startsWith("Malformed numeric value")) {
                    int q = msg.indexOf('\'');
                    String value = q >= 0 && msg.lastIndexOf('\'') > q ? msg.substring(q + 1, msg.lastIndexOf('\''))
                            : "?";
                    int line = e.getLocation() == null ? -1 : e.getLocation().getLineNr();
                    throw new DataException(file + ": field '" + dotted(p.getParsingContext()) + "'"
                            + (line > 0 ? " at line " + line : "") + " is " + value
                            + ", not a finite number; give a number", e);
                }
                throw syntax(file, e);
            }
        } catch (IOException e) {
            throw new DataException(file + ": cannot read: " + e.getMessage(), e);
        }
        return lines;
    }

    /**
     * SnakeYAML's messages span several lines with the source line and a caret under it; keep the lines that say
     * what is wrong and join them.
     */
    private static DataException syntax(String file, JsonProcessingException e) {
        JsonLocation loc = e.getLocation();
        String where = loc == null ? "" : " at line " + loc.getLineNr() + ", column " + loc.getColumnNr();
        String msg = e.getOriginalMessage() == null ? e.getClass().getSimpleName() : e.getOriginalMessage();
        // SnakeYAML marks the problem last ("in 'reader', line 2, column 1:"); the parser's own location can
        // lag behind at the end of the previous token
        Matcher mark = MARK.matcher(msg);
        while (mark.find()) {
            where = " at line " + mark.group(1) + ", column " + mark.group(2);
        }
        StringBuilder what = new StringBuilder();
        for (String l : msg.split("\\R")) {
            if (!l.isBlank() && !Character.isWhitespace(l.charAt(0))) {
                what.append(what.length() == 0 ? "" : ", ").append(l.strip());
            }
        }
        return new DataException(file + ": not valid YAML" + where + ": " + what, e);
    }

    /** @return the path of the parser's position as in messages: a[0].b */
    private static String dotted(JsonStreamContext ctx) {
        StringBuilder out = new StringBuilder();
        for (JsonStreamContext c = ctx; c != null && !c.inRoot(); c = c.getParent()) {
            String part = c.inArray() ? "[" + Math.max(0, c.getCurrentIndex()) + "]"
                    : (c.getParent() != null && !c.getParent().inRoot() ? "." : "") + c.getCurrentName();
            out.insert(0, part);
        }
        return out.toString();
    }
}
