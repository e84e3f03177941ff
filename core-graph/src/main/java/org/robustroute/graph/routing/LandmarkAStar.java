package org.robustroute.graph.routing;

import org.robustroute.graph.Weighting;

/**
 * A* with the landmark heuristic (ALT) of the graph's {@link Landmarks}, when the graph has them and they admit
 * the weighting; otherwise the geodesic bound of {@link AStar}. Either way the result is optimal; only the
 * number of settled nodes differs.
 */
public final class LandmarkAStar extends AStar {
    private final Landmarks landmarks;

    public LandmarkAStar(Weighting weighting) {
        super(weighting);
        Landmarks l = weighting.graph().landmarks();
        this.landmarks = l != null && l.admits(weighting) ? l : null;
    }

    /** @return true when the searches use the landmarks (false: the geodesic fallback) */
    public boolean usesLandmarks() {
        return landmarks != null;
    }

    @Override
    protected boolean cachesEstimates() {
        return landmarks != null;
    }

    @Override
    protected Heuristic heuristicFor(SearchEnds ends) {
        return landmarks != null ? landmarks.toTargets(ends.targetNodes()) : super.heuristicFor(ends);
    }

    @Override
    public String name() {
        return "alt";
    }
}
