package org.robustroute.graph.alt;

import java.util.List;

/**
 * What one alternative-route query found, with counts that explain it.
 *
 * @param routes           the best route first, then the accepted alternatives in the order they were accepted;
 *                         empty when the destination cannot be reached
 * @param candidates       distinct candidate routes within the stretch bound (one per plateau of via nodes)
 * @param checked          candidates that got the full check
 * @param rejectedLoop     candidates rejected because they pass a node or a piece of road twice
 * @param rejectedSharing  candidates rejected for sharing too much with an accepted route
 * @param rejectedLocal    candidates rejected by the T-test, or left undecided beyond the T-test search cap
 * @param settledNodes     nodes settled by the two-way search (both directions)
 * @param localSearches    point-to-point searches run by T-tests
 */
public record AlternativeSet(List<Alternative> routes, int candidates, int checked, int rejectedLoop,
                             int rejectedSharing, int rejectedLocal, int settledNodes, int localSearches) {

    public AlternativeSet {
        routes = List.copyOf(routes);
    }

    /** @return true when at least the best route exists */
    public boolean found() {
        return !routes.isEmpty();
    }

    /** @return the best route, or null when none */
    public Alternative best() {
        return routes.isEmpty() ? null : routes.get(0);
    }

    /** @return the number of routes besides the best one */
    public int alternativeCount() {
        return Math.max(0, routes.size() - 1);
    }
}
