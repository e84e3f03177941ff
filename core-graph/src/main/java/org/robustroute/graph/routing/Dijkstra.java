package org.robustroute.graph.routing;

import org.robustroute.graph.Weighting;

/** Plain unidirectional Dijkstra: A* with the zero heuristic. */
public final class Dijkstra extends AStar {

    public Dijkstra(Weighting weighting) {
        super(weighting, n -> 0);
    }

    @Override
    public String name() {
        return "dijkstra";
    }
}
