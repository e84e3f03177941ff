package org.robustroute.graph.routing;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import java.io.IOException;
import java.io.InputStream;
import java.util.Map;
import java.util.TreeMap;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.osm.RoadConfig;

/**
 * The landmark (ALT) preparation of {@code config/routing.yaml}: how many landmarks preprocessing computes and the
 * lower-bound speeds of their metric (road classes without a legal speed at their roads.yaml speed, capped), which no vehicle of {@code config/vehicles} and no plain weighting may
 * exceed (a weighting that does is refused the landmarks at query time and searched with the geodesic bound).
 *
 * @param count  landmarks per graph, 0 for none
 * @param speeds the lower-bound metric
 */
public record LandmarkConfig(int count, LowerBoundSpeeds speeds) {
    /** @return the settings of {@code routing.yaml}, validated */
    public static LandmarkConfig load(ConfigSource source) {
        String where = source.describe(RoutingConfig.FILE);
        try (InputStream in = source.open(RoutingConfig.FILE)) {
            JsonNode root = new ObjectMapper(new YAMLFactory()).readTree(in);
            if (root == null || !root.isObject()) {
                throw new DataException(where + ": expected a mapping of settings");
            }
            JsonNode c = root.get("landmarks");
            if (c == null || !c.isInt() || c.asInt() < 0 || c.asInt() > 64) {
                throw new DataException(where + ": field 'landmarks' must be a whole number 0..64 (0: no ALT"
                        + " preparation)");
            }
            Map<Integer, Double> byLand = new TreeMap<>();
            JsonNode lk = root.get("landmark_offroad_speed_kmh_by_class");
            if (lk != null) {
                if (!lk.isObject()) {
                    throw new DataException(where + ": field 'landmark_offroad_speed_kmh_by_class' must map LAS class"
                            + " codes to km/h");
                }
                for (var it = lk.fields(); it.hasNext(); ) {
                    var e = it.next();
                    int code;
                    try {
                        code = Integer.parseInt(e.getKey());
                    } catch (NumberFormatException ex) {
                        code = -1;
                    }
                    if (code < 0 || code > 255 || !e.getValue().isNumber() || !(e.getValue().asDouble() > 0)) {
                        throw new DataException(where + ": field 'landmark_offroad_speed_kmh_by_class': entry '"
                                + e.getKey() + "' must be a LAS class 0..255 with a positive speed in km/h");
                    }
                    byLand.put(code, e.getValue().asDouble());
                }
            }
            return new LandmarkConfig(c.asInt(), LowerBoundSpeeds.of(speed(root, "landmark_road_speed_kmh", where),
                    speed(root, "landmark_offroad_speed_kmh", where), RoadConfig.load(source), byLand));
        } catch (IOException e) {
            throw new DataException(where + ": not valid YAML: " + e.getMessage(), e);
        }
    }

    private static double speed(JsonNode root, String field, String where) {
        JsonNode n = root.get(field);
        if (n == null || !n.isNumber() || !(n.asDouble() > 0) || Double.isInfinite(n.asDouble())) {
            throw new DataException(where + ": field '" + field + "' must be a positive speed in km/h");
        }
        return n.asDouble();
    }
}
