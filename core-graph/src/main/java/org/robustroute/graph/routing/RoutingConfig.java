package org.robustroute.graph.routing;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import java.io.IOException;
import java.io.InputStream;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

/**
 * Defaults of plain routing, from {@code config/routing.yaml}.
 *
 * @param algorithm         the default algorithm
 * @param topSpeedKmh       cap on road speeds, km/h
 * @param offRoadSpeedKmh   speed on terrain and link edges, km/h
 * @param snapMaxDistanceM  largest allowed distance from a query point to the graph, m
 */
public record RoutingConfig(AlgorithmKind algorithm, double topSpeedKmh, double offRoadSpeedKmh,
                            double snapMaxDistanceM) {
    /** The file name inside the config directory. */
    public static final String FILE = "routing.yaml";

    /** @return the config read from the source, validated */
    public static RoutingConfig load(ConfigSource source) {
        String where = source.describe(FILE);
        try (InputStream in = source.open(FILE)) {
            JsonNode root = new ObjectMapper(new YAMLFactory()).readTree(in);
            if (root == null || !root.isObject()) {
                throw new DataException(where + ": expected a mapping of settings");
            }
            AlgorithmKind alg;
            try {
                alg = AlgorithmKind.parse(text(root, "algorithm", where));
            } catch (IllegalArgumentException e) {
                throw new DataException(where + ": field 'algorithm': " + e.getMessage());
            }
            return new RoutingConfig(alg, positive(root, "top_speed_kmh", where),
                    positive(root, "offroad_speed_kmh", where), positive(root, "snap_max_distance_m", where));
        } catch (IOException e) {
            throw new DataException(where + ": not valid YAML: " + e.getMessage(), e);
        }
    }

    private static String text(JsonNode root, String field, String where) {
        JsonNode n = root.get(field);
        if (n == null || !n.isTextual()) {
            throw new DataException(where + ": field '" + field + "' is missing or not text");
        }
        return n.asText();
    }

    private static double positive(JsonNode root, String field, String where) {
        JsonNode n = root.get(field);
        if (n == null || !n.isNumber()) {
            throw new DataException(where + ": field '" + field + "' is missing or not a number");
        }
        double v = n.asDouble();
        if (!(v > 0) || Double.isInfinite(v)) {
            throw new DataException(where + ": field '" + field + "' must be a positive number, got " + v);
        }
        return v;
    }
}
