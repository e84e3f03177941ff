package org.robustroute.graph.config;

import com.fasterxml.jackson.core.JsonPointer;
import com.fasterxml.jackson.databind.JsonNode;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.robustroute.graph.DataException;

/**
 * One mapping of a YAML config file with typed, range-checked getters: the one way every config file is read.
 * Every error is a {@link DataException} of one line naming the file, the field (dotted path from the root) and
 * the allowed range or values; unknown fields name their line and the nearest allowed one. Parsing refuses binary
 * and non-UTF-8 files, YAML syntax errors (line and column), duplicate keys and {@code .nan}/{@code .inf}.
 * <p>
 * A loader reads a file in a few lines:
 * <pre>
 * ConfigNode n = ConfigFiles.open(source, "routing.yaml");
 * n.allowOnly("top_speed_kmh", "offroad_speed_kmh");
 * double top = n.number("top_speed_kmh", 1, 300, "km/h");
 * </pre>
 */
public final class ConfigNode {
    private final String file;
    private final String path;
    private final JsonPointer pointer;
    private final JsonNode node;
    /** Line of every key of the file, by JSON pointer; shared by all nodes of one file. */
    private final Map<String, Integer> lines;

    private ConfigNode(String file, String path, JsonPointer pointer, JsonNode node, Map<String, Integer> lines) {
        this.file = file;
        this.path = path;
        this.pointer = pointer;
        this.node = node;
        this.lines = lines;
    }

    /**
     * Parses a YAML document whose root is a mapping.
     *
     * @param file name of the file for messages
     * @throws DataException for a file that is binary, not UTF-8, not valid YAML, has a key twice, holds a
     *                       non-finite number or is no mapping
     */
    public static ConfigNode parse(InputStream in, String file) {
        ConfigText.Parsed p = ConfigText.parse(in, file);
        JsonNode root = p.root();
        if (root == null || root.isMissingNode() || !root.isObject()) {
            throw new DataException(file + ": expected a YAML mapping of settings at the top level");
        }
        return new ConfigNode(file, "", JsonPointer.empty(), root, p.lines());
    }

    /** @return the file name used in messages */
    public String file() {
        return file;
    }

    private String field(String key) {
        return path.isEmpty() ? key : path + "." + key;
    }

    /** @return a DataException about the field, prefixed with the file */
    public DataException error(String key, String message) {
        return new DataException(file + ": field '" + field(key) + "' " + message);
    }

    /** @return the line of the key in the file (1 = first), or -1 when it is not there */
    public int line(String key) {
        Integer l = lines.get(pointer.appendProperty(key).toString());
        return l == null ? -1 : l;
    }

    private String at(String key) {
        int l = line(key);
        return l > 0 ? " at line " + l : "";
    }

    /** @return true when the key is present and not null */
    public boolean has(String key) {
        JsonNode v = node.get(key);
        return v != null && !v.isNull();
    }

    /** @return the keys of this mapping in file order */
    public List<String> keys() {
        List<String> out = new ArrayList<>();
        for (Iterator<String> it = node.fieldNames(); it.hasNext(); ) {
            out.add(it.next());
        }
        return out;
    }

    /**
     * Refuses keys other than the allowed ones, so that a typo is not silently ignored: the message names the
     * line, the nearest allowed key and all allowed keys.
     */
    public void allowOnly(String... allowed) {
        allowOnly(List.of(allowed));
    }

    /** As {@link #allowOnly(String...)}, for a list built by the caller (for example from enum constants). */
    public void allowOnly(Collection<String> allowed) {
        Set<String> ok = new LinkedHashSet<>(allowed);
        for (String k : keys()) {
            if (!ok.contains(k)) {
                String near = Spelling.nearest(k, ok);
                throw new DataException(file + ": unknown field '" + field(k) + "'" + at(k)
                        + (near == null ? "; allowed fields here: " : "; did you mean " + near + "? Allowed fields"
                        + " here: ") + String.join(", ", ok));
            }
        }
    }

    /**
     * @param unit for messages, for example {@code kg}
     * @return the required number, within [min, max]
     */
    public double number(String key, double min, double max, String unit) {
        if (!has(key)) {
            throw new DataException(file + ": missing field '" + field(key) + "' (" + range(min, max, unit) + ")");
        }
        return check(key, node.get(key), min, max, unit);
    }

    /**
     * @return the required finite number, for a value whose range the caller's constructor checks (so that the
     *         command line and the config file give the same message)
     */
    public double number(String key) {
        if (!has(key)) {
            throw new DataException(file + ": missing field '" + field(key) + "' (a number)");
        }
        return check(key, node.get(key), -Double.MAX_VALUE, Double.MAX_VALUE, "");
    }

    /** @return the required whole number, for a value whose range the caller's constructor checks */
    public int integer(String key) {
        double d = number(key);
        if (d != Math.rint(d) || Math.abs(d) > Integer.MAX_VALUE) {
            throw error(key, "must be a whole number, got " + fmt(d));
        }
        return (int) d;
    }

    /** @return the optional number within [min, max], or the default when absent */
    public double number(String key, double min, double max, String unit, double dflt) {
        return has(key) ? check(key, node.get(key), min, max, unit) : dflt;
    }

    private double check(String key, JsonNode v, double min, double max, String unit) {
        // no range to name when the caller's constructor checks it
        String named = min == -Double.MAX_VALUE && max == Double.MAX_VALUE ? "" : " (" + range(min, max, unit) + ")";
        if (!v.isNumber()) {
            // a block scalar may span lines: the refusal quotes it on one
            throw error(key, "must be a number" + named + ", got '" + v.asText().replaceAll("\\s+", " ").strip()
                    + "'");
        }
        double d = v.asDouble();
        if (!Double.isFinite(d)) {
            throw error(key, "is " + v.asText() + ", not a finite number" + named);
        }
        if (!(d >= min && d <= max)) {
            throw error(key, "is " + fmt(d) + ", outside the allowed range " + range(min, max, unit));
        }
        return d;
    }

    /** @return the required whole number within [min, max] */
    public int integer(String key, int min, int max, String unit) {
        double d = number(key, min, max, unit);
        if (d != Math.rint(d)) {
            throw error(key, "must be a whole number (" + range(min, max, unit) + "), got " + fmt(d));
        }
        return (int) d;
    }

    /** @return the required text, one of the allowed values (compared lower-case) */
    public String choice(String key, String... allowed) {
        if (!has(key)) {
            throw new DataException(file + ": missing field '" + field(key) + "' (one of " + String.join(", ", allowed)
                    + ")");
        }
        return choiceValue(key, allowed);
    }

    /** @return the optional text, one of the allowed values, or the default when absent */
    public String choiceOr(String key, String dflt, String... allowed) {
        return has(key) ? choiceValue(key, allowed) : dflt;
    }

    private String choiceValue(String key, String... allowed) {
        String s = node.get(key).asText().trim().toLowerCase(Locale.ROOT);
        for (String a : allowed) {
            if (a.equals(s)) {
                return s;
            }
        }
        throw error(key, "is '" + node.get(key).asText() + "'; allowed values: " + String.join(", ", allowed));
    }

    /** @return the required text (a single value) */
    public String text(String key) {
        JsonNode v = node.get(key);
        if (v == null || v.isNull()) {
            throw new DataException(file + ": missing field '" + field(key) + "'");
        }
        if (!v.isValueNode()) {
            throw error(key, "must be a single value, not a list or mapping");
        }
        return v.asText();
    }

    /** @return the optional text, or the default */
    public String text(String key, String dflt) {
        return has(key) ? node.get(key).asText() : dflt;
    }

    /** @return the required true or false */
    public boolean flag(String key) {
        if (!has(key)) {
            throw new DataException(file + ": missing field '" + field(key) + "' (true or false)");
        }
        return flagValue(key);
    }

    /** @return the optional true or false, or the default when absent */
    public boolean flag(String key, boolean dflt) {
        return has(key) ? flagValue(key) : dflt;
    }

    private boolean flagValue(String key) {
        JsonNode v = node.get(key);
        if (!v.isBoolean()) {
            throw error(key, "must be true or false, got '" + v.asText() + "'");
        }
        return v.asBoolean();
    }

    /** @return the required non-empty list of texts (scalars) */
    public List<String> texts(String key) {
        JsonNode v = node.get(key);
        if (v == null || v.isNull()) {
            throw new DataException(file + ": missing field '" + field(key) + "' (a list of values)");
        }
        if (!v.isArray() || v.isEmpty()) {
            throw error(key, "must be a non-empty list of values");
        }
        List<String> out = new ArrayList<>();
        for (int i = 0; i < v.size(); i++) {
            if (!v.get(i).isValueNode()) {
                throw error(key + "[" + i + "]", "must be a single value, not a list or mapping");
            }
            out.add(v.get(i).asText());
        }
        return out;
    }

    /** @return the required list of whole numbers, each within [min, max] */
    public int[] integers(String key, int min, int max, String unit) {
        double[] d = numbers(key, min, max, unit);
        int[] out = new int[d.length];
        for (int i = 0; i < d.length; i++) {
            if (d[i] != Math.rint(d[i])) {
                throw error(key + "[" + i + "]", "must be a whole number (" + range(min, max, unit) + "), got "
                        + fmt(d[i]));
            }
            out[i] = (int) d[i];
        }
        return out;
    }

    /** @return the required non-empty list of mappings, as nodes named {@code key[i]} */
    public List<ConfigNode> children(String key) {
        JsonNode v = node.get(key);
        if (v == null || v.isNull()) {
            throw new DataException(file + ": missing field '" + field(key) + "' (a list of mappings)");
        }
        if (!v.isArray() || v.isEmpty()) {
            throw error(key, "must be a non-empty list of mappings");
        }
        List<ConfigNode> out = new ArrayList<>();
        for (int i = 0; i < v.size(); i++) {
            if (!v.get(i).isObject()) {
                throw error(key + "[" + i + "]", "must be a mapping of settings");
            }
            out.add(new ConfigNode(file, field(key) + "[" + i + "]", pointer.appendProperty(key).appendIndex(i),
                    v.get(i), lines));
        }
        return out;
    }

    /** @return the required nested mapping */
    public ConfigNode child(String key) {
        if (!has(key)) {
            throw new DataException(file + ": missing section '" + field(key) + "'");
        }
        JsonNode v = node.get(key);
        if (!v.isObject()) {
            throw error(key, "must be a mapping of settings");
        }
        return new ConfigNode(file, field(key), pointer.appendProperty(key), v, lines);
    }

    /** @return the nested mapping, or null when absent */
    public ConfigNode optionalChild(String key) {
        return has(key) ? child(key) : null;
    }

    /**
     * @return the required list of numbers, each within [min, max]
     */
    public double[] numbers(String key, double min, double max, String unit) {
        if (!has(key)) {
            throw new DataException(file + ": missing field '" + field(key) + "' (a list of numbers, "
                    + range(min, max, unit) + ")");
        }
        return numberList(key, node.get(key), min, max, unit);
    }

    private double[] numberList(String key, JsonNode v, double min, double max, String unit) {
        if (!v.isArray()) {
            throw error(key, "must be a list of numbers (" + range(min, max, unit) + ")");
        }
        double[] out = new double[v.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = check(key + "[" + i + "]", v.get(i), min, max, unit);
        }
        return out;
    }

    /** @return the optional list of words (YAML strings), empty when absent */
    public List<String> words(String key) {
        List<String> out = new ArrayList<>();
        if (!has(key)) {
            return out;
        }
        JsonNode v = node.get(key);
        if (!v.isArray()) {
            throw error(key, "must be a list of words, for example [hgv, goods]");
        }
        for (int i = 0; i < v.size(); i++) {
            if (!v.get(i).isTextual() || v.get(i).asText().isBlank()) {
                throw error(key + "[" + i + "]", "must be a word, got '" + v.get(i).asText() + "'");
            }
            out.add(v.get(i).asText().trim());
        }
        return out;
    }

    /** @return a list of number lists, for tables such as [[w, c, phi], ...]; checked by the caller */
    public List<double[]> rows(String key, int width) {
        if (!has(key) || !node.get(key).isArray() || node.get(key).isEmpty()) {
            throw new DataException(file + ": field '" + field(key) + "' must be a non-empty list of rows of "
                    + width + " numbers");
        }
        List<double[]> out = new ArrayList<>();
        JsonNode arr = node.get(key);
        for (int i = 0; i < arr.size(); i++) {
            JsonNode row = arr.get(i);
            if (!row.isArray() || row.size() != width) {
                throw error(key + "[" + i + "]", "must be a list of " + width + " numbers");
            }
            out.add(numberList(key + "[" + i + "]", row, -Double.MAX_VALUE, Double.MAX_VALUE, ""));
        }
        return out;
    }

    /** @return {@code min .. max unit} for messages */
    public static String range(double min, double max, String unit) {
        String u = unit == null || unit.isEmpty() ? "" : " " + unit;
        if (max == Double.MAX_VALUE || max == Double.POSITIVE_INFINITY) {
            return "at least " + fmt(min) + u;
        }
        return fmt(min) + " .. " + fmt(max) + u;
    }

    /** @return the number without a trailing {@code .0} for messages */
    public static String fmt(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        return Double.toString(d);
    }
}
