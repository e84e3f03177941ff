package org.robustroute.graph.routing;

import java.util.Map;
import java.util.TreeMap;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;
import org.robustroute.graph.osm.RoadConfig;

/**
 * The landmark (ALT) preparation of {@code config/routing.yaml}: how many landmarks preprocessing computes and the
 * lower-bound speeds of their metric (road classes without a legal speed at their roads.yaml speed, capped),
 * which no vehicle of {@code config/vehicles} and no plain weighting may exceed (a weighting that does is refused
 * the landmarks at query time and searched without them).
 *
 * @param count  landmarks per graph, 0 for none
 * @param speeds the lower-bound metric
 */
public record LandmarkConfig(int count, LowerBoundSpeeds speeds) {
    /** Keys of routing.yaml this reads; {@link RoutingConfig} allows them. */
    static final String[] KEYS = {"landmarks", "landmark_road_speed_kmh", "landmark_offroad_speed_kmh",
        "landmark_offroad_speed_kmh_by_class"};
    private static final double MAX_KMH = 300;

    /** @return the settings of {@code routing.yaml}, validated */
    public static LandmarkConfig load(ConfigSource source) {
        ConfigNode n = ConfigFiles.open(source, RoutingConfig.FILE);
        int count = n.integer("landmarks", 0, 64, "landmarks");
        double road = n.number("landmark_road_speed_kmh", 1, MAX_KMH, "km/h");
        double off = n.number("landmark_offroad_speed_kmh", 0.1, MAX_KMH, "km/h");
        Map<Integer, Double> byLand = new TreeMap<>();
        ConfigNode by = n.optionalChild("landmark_offroad_speed_kmh_by_class");
        if (by != null) {
            for (String key : by.keys()) {
                int code;
                try {
                    code = Integer.parseInt(key);
                } catch (NumberFormatException e) {
                    code = -1;
                }
                if (code < 0 || code > 255) {
                    throw by.error(key, "is not a LAS class code 0..255");
                }
                byLand.put(code, by.number(key, 0.1, MAX_KMH, "km/h"));
            }
        }
        return new LandmarkConfig(count, LowerBoundSpeeds.of(road, off, RoadConfig.load(source), byLand));
    }
}
