package org.robustroute.graph.routing;

import org.robustroute.graph.Weighting;

/**
 * Bidirectional A* on the average potential of the graph's landmark bounds (bidirectional ALT), when the graph
 * has landmarks and they admit the weighting; otherwise plain bidirectional Dijkstra. Exact either way.
 */
public final class BidirectionalLandmarkAStar extends BidirectionalAStar {
    private final Landmarks landmarks;

    public BidirectionalLandmarkAStar(Weighting weighting) {
        super(weighting, false);
        Landmarks l = weighting.graph().landmarks();
        this.landmarks = l != null && l.admits(weighting) ? l : null;
    }

    /** @return true when the searches use the landmarks (false: bidirectional Dijkstra) */
    public boolean usesLandmarks() {
        return landmarks != null;
    }

    @Override
    protected Heuristic potentialFor(SearchEnds ends) {
        return landmarks == null ? null : landmarks.averagePotential(ends.sourceNodes(), ends.targetNodes());
    }

    @Override
    public String name() {
        return "bialt";
    }
}
