package org.robustroute.graph;

/**
 * A weighting that also knows each edge's risk: {@code -ln P} for the edge's success probability P, so that the
 * risk of a path is the sum over its edges (P_path is the product). Used for the time vs robustness trade-off.
 */
public interface RiskWeighting extends Weighting {
    /**
     * @return {@code -ln P} of the directed edge, never negative or NaN: 0 for a certain edge, +Infinity for an
     * infeasible one
     */
    double risk(int edge);
}
