package org.robustroute.graph.routing;

/** A lower bound of the remaining cost from a node to the search's targets, for A*. */
@FunctionalInterface
public interface Heuristic {
    /** @return a lower bound of the cost from the node to the nearest target; +Infinity when none is reachable */
    double estimate(int node);
}
