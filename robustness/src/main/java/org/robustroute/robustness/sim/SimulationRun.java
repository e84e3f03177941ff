package org.robustroute.robustness.sim;

import java.util.List;

/**
 * The simulation of a set of routes shown together, with the colour scale they share: each finite penalty is
 * divided by the worst finite penalty over all routes and points of the run (the study's eq. 2.11). The study
 * divided by the worst penalty of any kind, which a single cut point (infinite penalty) turns into 0 everywhere;
 * here cuts are left out of the maximum and drawn apart (magenta).
 */
public final class SimulationRun {
    private final List<RouteSimulation> routes;
    private final double worstFinite;

    SimulationRun(List<RouteSimulation> routes) {
        this.routes = List.copyOf(routes);
        double w = 0;
        for (RouteSimulation r : routes) {
            w = Math.max(w, r.statistics().maxFinite());
        }
        this.worstFinite = w;
    }

    /** @return one simulation per route, in the order given */
    public List<RouteSimulation> routes() {
        return routes;
    }

    /** @return the worst finite penalty over every route and point, seconds (weighting units) */
    public double worstFinitePenalty() {
        return worstFinite;
    }

    /**
     * @return the colour value of a verdict in [0, 1] (eq. 2.11 over finite penalties), NaN for a cut; 0 for every
     * point when no block costs anything
     */
    public double colourValue(BlockVerdict v) {
        if (v.cut()) {
            return Double.NaN;
        }
        return worstFinite > 0 ? v.penalty() / worstFinite : 0;
    }
}
