package org.robustroute.robustness.sim;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import java.io.IOException;
import java.io.InputStream;
import java.util.Iterator;
import java.util.Set;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

/** Reads the simulation defaults from {@code config/simulation.yaml}, with errors naming the file and the field. */
public final class SimulationConfig {
    /** The file name inside the config directory. */
    public static final String FILE = "simulation.yaml";
    private static final Set<String> KNOWN = Set.of("spacing_m", "random_points", "random_seed", "radius_m",
            "tolerance_min", "model", "threads", "merge_runs", "histogram_bins", "confidence_z");

    private SimulationConfig() {
    }

    /** @return the defaults from the source, validated; the fast method */
    public static SimulationSettings load(ConfigSource source) {
        String where = source.describe(FILE);
        try (InputStream in = source.open(FILE)) {
            return parse(new ObjectMapper(new YAMLFactory()).readTree(in), where);
        } catch (IOException e) {
            throw new DataException(where + ": not valid YAML: " + e.getMessage(), e);
        }
    }

    /** @return the settings in the parsed document; {@code where} names it in messages */
    static SimulationSettings parse(JsonNode root, String where) {
        if (root == null || !root.isObject()) {
            throw new DataException(where + ": expected a mapping of settings");
        }
        for (Iterator<String> it = root.fieldNames(); it.hasNext(); ) {
            String f = it.next();
            if (!KNOWN.contains(f)) {
                throw new DataException(where + ": unknown field '" + f + "'; known fields: "
                        + String.join(", ", new java.util.TreeSet<>(KNOWN)));
            }
        }
        double spacing = number(root, "spacing_m", where);
        int random = integer(root, "random_points", where);
        long seed = (long) number(root, "random_seed", where);
        double radius = number(root, "radius_m", where);
        double toleranceMin = number(root, "tolerance_min", where);
        JsonNode m = root.get("model");
        if (m == null || !m.isTextual()) {
            throw new DataException(where + ": field 'model' is missing or not text; use discovered or known");
        }
        PenaltyModel model;
        try {
            model = PenaltyModel.parse(m.asText());
        } catch (IllegalArgumentException e) {
            throw new DataException(where + ": field 'model': " + e.getMessage());
        }
        int threads = integer(root, "threads", where);
        JsonNode merge = root.get("merge_runs");
        if (merge == null || !merge.isBoolean()) {
            throw new DataException(where + ": field 'merge_runs' is missing or not true/false");
        }
        int bins = integer(root, "histogram_bins", where);
        double z = number(root, "confidence_z", where);
        try {
            return new SimulationSettings(spacing, random, seed, radius, toleranceMin * 60, model, threads,
                    merge.asBoolean(), bins, z, DetourMethod.FAST);
        } catch (IllegalArgumentException e) {
            throw new DataException(where + ": " + e.getMessage());
        }
    }

    private static double number(JsonNode root, String field, String where) {
        JsonNode n = root.get(field);
        if (n == null || !n.isNumber()) {
            throw new DataException(where + ": field '" + field + "' is missing or not a number");
        }
        double v = n.asDouble();
        if (Double.isNaN(v) || Double.isInfinite(v)) {
            throw new DataException(where + ": field '" + field + "' must be a finite number, got " + v);
        }
        return v;
    }

    private static int integer(JsonNode root, String field, String where) {
        JsonNode n = root.get(field);
        if (n == null || !n.isIntegralNumber() || !n.canConvertToInt()) {
            throw new DataException(where + ": field '" + field + "' is missing or not a whole number");
        }
        return n.asInt();
    }
}
