package org.robustroute.graph.routing;

/**
 * The start and end of a search as sets of nodes with initial costs, so that a route can begin or end part-way
 * along an edge: a snapped point on edge u-&gt;v enters the search as node v with the cost of the rest of that
 * edge (and node u with the cost of the way back, where the road is two-way).
 *
 * @param sourceNodes   nodes the search starts from
 * @param sourceWeights cost already paid to reach each source node (same weighting as the search)
 * @param targetNodes   nodes where the search may end
 * @param targetWeights cost still to pay from each target node to the true destination
 */
public record SearchEnds(int[] sourceNodes, double[] sourceWeights, int[] targetNodes, double[] targetWeights) {

    /** @return plain node-to-node ends */
    public static SearchEnds of(int from, int to) {
        return new SearchEnds(new int[]{from}, new double[]{0}, new int[]{to}, new double[]{0});
    }

    public SearchEnds {
        if (sourceNodes.length != sourceWeights.length || targetNodes.length != targetWeights.length) {
            throw new IllegalArgumentException("nodes and weights differ in length");
        }
    }
}
