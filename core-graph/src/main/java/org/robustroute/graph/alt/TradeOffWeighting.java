package org.robustroute.graph.alt;

import org.robustroute.graph.Graph;
import org.robustroute.graph.RiskWeighting;
import org.robustroute.graph.Weighting;

/**
 * The scalarised cost {@code timeFactor * weight + riskFactor * risk} of a {@link RiskWeighting}, for sweeping the
 * time vs robustness trade-off; {@link #time} stays the base weighting's travel time.
 */
final class TradeOffWeighting implements Weighting {
    private final RiskWeighting base;
    private final double timeFactor;
    private final double riskFactor;

    /**
     * @param timeFactor factor of the base weight (seconds), dimensionless, &gt;= 0
     * @param riskFactor seconds per unit of risk (-ln P), &gt;= 0
     */
    TradeOffWeighting(RiskWeighting base, double timeFactor, double riskFactor) {
        this.base = base;
        this.timeFactor = timeFactor;
        this.riskFactor = riskFactor;
    }

    @Override
    public Graph graph() {
        return base.graph();
    }

    @Override
    public double weight(int edge) {
        double w = base.weight(edge);
        double r = base.risk(edge);
        if (w == Double.POSITIVE_INFINITY || r == Double.POSITIVE_INFINITY) {
            return Double.POSITIVE_INFINITY;
        }
        return timeFactor * w + riskFactor * r;
    }

    @Override
    public double time(int edge) {
        return base.time(edge);
    }

    @Override
    public double minWeightPerMetre() {
        return timeFactor * base.minWeightPerMetre();
    }

    @Override
    public String name() {
        return base.name() + "+risk";
    }

    /**
     * @return the base weighting when the time counts at least fully ({@code timeFactor >= 1}): the risk is never
     * negative, so no edge is cheaper here than there (in floating point too: rounding is monotonic); else null
     */
    @Override
    public Weighting atLeast() {
        return timeFactor >= 1 && riskFactor >= 0 ? base : null;
    }
}
