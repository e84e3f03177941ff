package org.robustroute.graph.config;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.robustroute.graph.DataException;

/**
 * One mapping of a YAML config file with typed, range-checked getters. Every error is a {@link DataException}
 * naming the file, the field (dotted path from the root) and the allowed range or values.
 */
public final class ConfigNode {
    private static final ObjectMapper YAML = new ObjectMapper(new YAMLFactory());

    private final String file;
    private final String path;
    private final JsonNode node;

    private ConfigNode(String file, String path, JsonNode node) {
        this.file = file;
        this.path = path;
        this.node = node;
    }

    /**
     * Parses a YAML document whose root is a mapping.
     *
     * @param file name of the file for messages
     */
    public static ConfigNode parse(InputStream in, String file) {
        try (in) {
            JsonNode root = YAML.readTree(in);
            if (root == null || !root.isObject()) {
                throw new DataException(file + ": expected a YAML mapping of settings at the top level");
            }
            return new ConfigNode(file, "", root);
        } catch (JsonProcessingException e) {
            JsonLocation loc = e.getLocation();
            String where = loc == null ? "" : " at line " + loc.getLineNr() + ", column " + loc.getColumnNr();
            throw new DataException(file + ": not valid YAML" + where + ": " + e.getOriginalMessage(), e);
        } catch (IOException e) {
            throw new DataException(file + ": cannot read: " + e.getMessage(), e);
        }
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

    /** Refuses keys other than the allowed ones, so that a typo is not silently ignored. */
    public void allowOnly(String... allowed) {
        Set<String> ok = new LinkedHashSet<>(List.of(allowed));
        for (String k : keys()) {
            if (!ok.contains(k)) {
                throw new DataException(file + ": unknown field '" + field(k) + "'; allowed fields here: "
                        + String.join(", ", ok));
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

    /** @return the optional number within [min, max], or the default when absent */
    public double number(String key, double min, double max, String unit, double dflt) {
        return has(key) ? check(key, node.get(key), min, max, unit) : dflt;
    }

    private double check(String key, JsonNode v, double min, double max, String unit) {
        if (!v.isNumber()) {
            throw error(key, "must be a number (" + range(min, max, unit) + "), got '" + v.asText() + "'");
        }
        double d = v.asDouble();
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

    /** @return the optional text, or the default */
    public String text(String key, String dflt) {
        return has(key) ? node.get(key).asText() : dflt;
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
        return new ConfigNode(file, field(key), v);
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
