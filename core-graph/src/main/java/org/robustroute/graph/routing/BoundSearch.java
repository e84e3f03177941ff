package org.robustroute.graph.routing;

/** One direction of the lower-bound metric, as the landmark preparation searches it. */
interface BoundSearch {
    /**
     * @return integer distances over the bounds from the origin, milliseconds, indexed by node id;
     * {@link Landmarks#UNREACHABLE} where it does not reach
     */
    int[] distancesFrom(int origin);

    /** @return true when an edge leaves the node in this direction */
    boolean hasEdges(int node);
}
