package org.robustroute.graph.routing;

import java.util.Locale;
import org.robustroute.graph.Weighting;

/**
 * The point-to-point algorithms a user can choose. All give the same optimal cost; {@code alt} and {@code bialt} use
 * the graph's landmarks where they admit the weighting, else the geodesic A* bound and bidirectional Dijkstra.
 */
public enum AlgorithmKind {
    DIJKSTRA, BIDIJKSTRA, ASTAR, BIASTAR, ALT, BIALT;

    /** @return a new instance of the algorithm over the weighting; a landmark search evaluates every landmark */
    public RoutingAlgorithm create(Weighting w) {
        return create(w, Landmarks.MAX_COUNT);
    }

    /**
     * @param activeLandmarks how many of the graph's landmarks {@code alt} and {@code bialt} evaluate per query,
     *                        those that bound its cost best (1 .. 64; all when the graph has no more;
     *                        {@link RoutingConfig#activeLandmarks()} is the configured count)
     * @return a new instance of the algorithm over the weighting
     */
    public RoutingAlgorithm create(Weighting w, int activeLandmarks) {
        return switch (this) {
            case DIJKSTRA -> new Dijkstra(w);
            case BIDIJKSTRA -> new BidirectionalDijkstra(w);
            case ASTAR -> new AStar(w);
            case BIASTAR -> new BidirectionalAStar(w);
            case ALT -> new LandmarkAStar(w, activeLandmarks);
            case BIALT -> new BidirectionalLandmarkAStar(w, activeLandmarks);
        };
    }

    /** @return the lower-case command-line name */
    public String cliName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** @throws IllegalArgumentException listing the valid names */
    public static AlgorithmKind parse(String name) {
        for (AlgorithmKind k : values()) {
            if (k.cliName().equalsIgnoreCase(name)) {
                return k;
            }
        }
        throw new IllegalArgumentException("unknown algorithm '" + name
                + "'; use dijkstra, bidijkstra, astar, biastar, alt or bialt (landmarks)");
    }
}
