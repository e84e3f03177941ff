package org.robustroute.graph.routing;

import org.robustroute.graph.Weighting;

/**
 * Bidirectional A* on the average potential of the graph's landmark bounds (bidirectional ALT), when the graph
 * has landmarks and they admit the weighting; otherwise plain bidirectional Dijkstra. Exact either way.
 */
public final class BidirectionalLandmarkAStar extends BidirectionalAStar {
    private final Landmarks landmarks;
    private final int active;

    /** Evaluates every landmark: the strongest bound, the most reads per node. */
    public BidirectionalLandmarkAStar(Weighting weighting) {
        this(weighting, Landmarks.MAX_COUNT);
    }

    /**
     * @param activeLandmarks how many of the graph's landmarks each query evaluates, those that bound the cost
     *                        between its ends best (1 .. 64; all of them when the graph has no more)
     */
    public BidirectionalLandmarkAStar(Weighting weighting, int activeLandmarks) {
        super(weighting, false);
        if (activeLandmarks < 1 || activeLandmarks > Landmarks.MAX_COUNT) {
            throw new IllegalArgumentException("active landmarks must be 1.." + Landmarks.MAX_COUNT + ", got "
                    + activeLandmarks);
        }
        Landmarks l = weighting.graph().landmarks();
        this.landmarks = l != null && l.admits(weighting) ? l : null;
        this.active = activeLandmarks;
    }

    /** @return true when the searches use the landmarks (false: bidirectional Dijkstra) */
    public boolean usesLandmarks() {
        return landmarks != null;
    }

    @Override
    protected Heuristic potentialFor(SearchEnds ends) {
        if (landmarks == null) {
            return null;
        }
        LandmarkBounds b = landmarks.activeBounds(ends.sourceNodes(), ends.targetNodes(), active);
        return v -> (b.finiteToTargets(v) - b.finiteFromSources(v)) * 0.0005;
    }

    @Override
    public String name() {
        return "bialt";
    }
}
