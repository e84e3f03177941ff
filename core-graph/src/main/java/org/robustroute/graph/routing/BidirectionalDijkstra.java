package org.robustroute.graph.routing;

import org.robustroute.graph.Weighting;

/**
 * Dijkstra from the sources forward and from the targets backward (over the reverse index), alternating by the
 * smaller queue head, stopping when the two heads together reach the best meeting cost found: bidirectional A*
 * with the zero potential.
 */
public final class BidirectionalDijkstra extends BidirectionalAStar {

    public BidirectionalDijkstra(Weighting weighting) {
        super(weighting, false);
    }

    @Override
    public String name() {
        return "bidijkstra";
    }
}
