package org.robustroute.graph.routing;

/**
 * What a point-to-point search found.
 *
 * @param found       false when no target is reachable
 * @param edges       edge ids from the chosen source node to the chosen target node
 * @param weight      total cost including the source and target initial costs
 * @param sourceIndex index into {@link SearchEnds#sourceNodes()} of the source used, -1 when not found
 * @param targetIndex index into {@link SearchEnds#targetNodes()} of the target used, -1 when not found
 * @param visited     nodes settled by the search (both directions for bidirectional searches)
 */
public record SearchResult(boolean found, int[] edges, double weight, int sourceIndex, int targetIndex, int visited) {

    static SearchResult notFound(int visited) {
        return new SearchResult(false, new int[0], Double.POSITIVE_INFINITY, -1, -1, visited);
    }
}
