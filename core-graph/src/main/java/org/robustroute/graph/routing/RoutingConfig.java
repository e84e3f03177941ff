package org.robustroute.graph.routing;

import java.util.Arrays;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;

/**
 * Defaults of plain routing, from {@code config/routing.yaml}.
 *
 * @param algorithm         the default algorithm
 * @param topSpeedKmh       cap on road speeds, km/h
 * @param offRoadSpeedKmh   speed on terrain and link edges, km/h
 * @param snapMaxDistanceM  largest allowed distance from a query point to the graph, m
 * @param activeLandmarks   how many of the graph's landmarks a landmark search evaluates: those that bound the
 *                          cost between the query's ends best
 */
public record RoutingConfig(AlgorithmKind algorithm, double topSpeedKmh, double offRoadSpeedKmh,
                            double snapMaxDistanceM, int activeLandmarks) {
    /** The file name inside the config directory. */
    public static final String FILE = "routing.yaml";
    /** Fastest speed a road or vehicle plausibly allows, km/h: anything above is a typo. */
    private static final double MAX_KMH = 300;

    /** @return the config read from the source, validated */
    public static RoutingConfig load(ConfigSource source) {
        ConfigNode n = ConfigFiles.open(source, FILE);
        java.util.List<String> keys = new java.util.ArrayList<>(java.util.List.of("algorithm", "top_speed_kmh",
                "offroad_speed_kmh", "snap_max_distance_m", "landmarks_active"));
        keys.addAll(java.util.List.of(LandmarkConfig.KEYS));
        n.allowOnly(keys);
        AlgorithmKind alg = AlgorithmKind.parse(n.choice("algorithm",
                Arrays.stream(AlgorithmKind.values()).map(AlgorithmKind::cliName).toArray(String[]::new)));
        return new RoutingConfig(alg, n.number("top_speed_kmh", 1, MAX_KMH, "km/h"),
                n.number("offroad_speed_kmh", 0.1, MAX_KMH, "km/h"),
                n.number("snap_max_distance_m", 1, 1_000_000, "m"),
                n.integer("landmarks_active", 1, Landmarks.MAX_COUNT, "landmarks"));
    }
}
