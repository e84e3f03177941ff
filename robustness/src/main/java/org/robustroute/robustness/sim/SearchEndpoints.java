package org.robustroute.robustness.sim;

import org.robustroute.graph.routing.EdgePath;

/**
 * Where a detour search may start or end: graph nodes with the cost already paid (sources) or still to pay
 * (targets), and for each the piece of the route's end edge that cost stands for (null when the node is the end
 * point itself), so a block can close that piece.
 *
 * @param nodes  node ids
 * @param costs  cost per node, weighting units; +Infinity for a closed piece
 * @param pieces the end-edge piece per node in travel order, or null
 */
record SearchEndpoints(int[] nodes, double[] costs, EdgePath.Segment[] pieces) {

    /** @return a copy with the given costs */
    SearchEndpoints withCosts(double[] newCosts) {
        return new SearchEndpoints(nodes, newCosts, pieces);
    }

    /** @return a single node with cost 0 */
    static SearchEndpoints node(int node) {
        return new SearchEndpoints(new int[]{node}, new double[]{0}, new EdgePath.Segment[]{null});
    }
}
