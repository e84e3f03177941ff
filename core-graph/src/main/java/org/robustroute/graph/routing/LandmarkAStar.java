package org.robustroute.graph.routing;

import org.robustroute.graph.Weighting;

/**
 * A* with the landmark heuristic (ALT) of the graph's {@link Landmarks}, when the graph has them and they admit
 * the weighting; otherwise the geodesic bound of {@link AStar}. Either way the result is optimal; only the
 * number of settled nodes differs.
 */
public final class LandmarkAStar extends AStar {
    private final Landmarks landmarks;
    private final int active;

    /** Evaluates every landmark: the strongest bound, the most reads per node. */
    public LandmarkAStar(Weighting weighting) {
        this(weighting, Landmarks.MAX_COUNT);
    }

    /**
     * @param activeLandmarks how many of the graph's landmarks each query evaluates, those that bound the cost
     *                        between its ends best (1 .. 64; all of them when the graph has no more)
     */
    public LandmarkAStar(Weighting weighting, int activeLandmarks) {
        super(weighting);
        if (activeLandmarks < 1 || activeLandmarks > Landmarks.MAX_COUNT) {
            throw new IllegalArgumentException("active landmarks must be 1.." + Landmarks.MAX_COUNT + ", got "
                    + activeLandmarks);
        }
        Landmarks l = weighting.graph().landmarks();
        this.landmarks = l != null && l.admits(weighting) ? l : null;
        this.active = activeLandmarks;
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
        if (landmarks == null) {
            return super.heuristicFor(ends);
        }
        LandmarkBounds b = landmarks.activeBounds(ends.sourceNodes(), ends.targetNodes(), active);
        return v -> {
            long ms = b.toTargets(v);
            return ms == LandmarkBounds.UNREACHABLE_MS ? Double.POSITIVE_INFINITY : ms * 0.001;
        };
    }

    @Override
    public String name() {
        return "alt";
    }
}
