package org.robustroute.graph.routing;

/**
 * A point-to-point shortest path search over one {@link org.robustroute.graph.Weighting}. Instances keep their
 * work arrays between queries and are not thread-safe: use one per thread.
 */
public interface RoutingAlgorithm {

    /** @return the cheapest way from any source to any target, initial costs included */
    SearchResult search(SearchEnds ends);

    /** @return the cheapest way from node {@code from} to node {@code to} */
    default SearchResult search(int from, int to) {
        return search(SearchEnds.of(from, to));
    }

    /** @return a short name, for example {@code astar} */
    String name();
}
