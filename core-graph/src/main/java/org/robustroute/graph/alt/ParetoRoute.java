package org.robustroute.graph.alt;

import org.robustroute.graph.routing.EdgePath;

/**
 * One route of the supported time vs robustness front.
 *
 * @param path   the route, costed with the risk weighting's own weight (seconds)
 * @param kind   fastest, most robust, or a trade-off between them
 * @param timeS  travel time: the risk weighting's weight along the route, seconds (the time objective)
 * @param risk   sum of -ln P over the route (pieces of edges counted by their share), dimensionless
 * @param lambda the trade-off weight, seconds per unit of risk, of the cost time + lambda * risk the route
 *               minimises (0 for the fastest, +Infinity for the most robust)
 */
public record ParetoRoute(EdgePath path, Kind kind, double timeS, double risk, double lambda) {

    /** Where the route sits on the front. */
    public enum Kind { FASTEST, TRADE_OFF, MOST_ROBUST }

    /** @return the route's success probability exp(-risk), 0..1 */
    public double probability() {
        return Math.exp(-risk);
    }

    /** @return true when this route is at least as good in both objectives and better in one */
    public boolean dominates(ParetoRoute o) {
        return timeS <= o.timeS && risk <= o.risk && (timeS < o.timeS || risk < o.risk);
    }
}
