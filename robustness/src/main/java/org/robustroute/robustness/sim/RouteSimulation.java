package org.robustroute.robustness.sim;

import java.util.List;
import org.robustroute.graph.routing.EdgePath;

/** The roadblock simulation of one route: every sample point's verdict, the merged stretches and the statistics. */
public final class RouteSimulation {
    /** Name of the re-routability factor in the robustness index and in {@code config/robustness.yaml}. */
    public static final String REROUTE = "reroute";

    private final RouteContext context;
    private final List<SampleResult> samples;
    private final List<Stretch> stretches;
    private final RouteStatistics statistics;
    private final SimulationSettings settings;

    RouteSimulation(RouteContext context, List<SampleResult> samples, List<Stretch> stretches,
                    RouteStatistics statistics, SimulationSettings settings) {
        this.context = context;
        this.samples = List.copyOf(samples);
        this.stretches = List.copyOf(stretches);
        this.statistics = statistics;
        this.settings = settings;
    }

    /** @return the simulated route */
    public EdgePath route() {
        return context.route;
    }

    /** @return the route's cost under the simulation's weighting (seconds for time weightings) */
    public double routeCost() {
        return context.routeCost;
    }

    /** @return the route's length, metres */
    public double lengthM() {
        return context.lengthM;
    }

    /** @return every sample point with its verdict, ordered along the route */
    public List<SampleResult> samples() {
        return samples;
    }

    /** @return consecutive points with the same outcome merged, ordered along the route */
    public List<Stretch> stretches() {
        return stretches;
    }

    /** @return the penalty statistics */
    public RouteStatistics statistics() {
        return statistics;
    }

    /** @return the settings the route was simulated with */
    public SimulationSettings settings() {
        return settings;
    }

    /** @return the route's polyline between two distances from its start, {lats, lons}, degrees */
    public double[][] polyline(double fromM, double toM) {
        return context.polyline(fromM, toM);
    }

    /** @return the sum of the detour searches' settled nodes over all sample points (work measure) */
    public long settledNodes() {
        long s = 0;
        for (SampleResult r : samples) {
            s += r.verdict().settledNodes();
        }
        return s;
    }

    /**
     * @return the re-routability factor of the robustness index (MODELS.md section 9): the share of the route's
     * length whose block penalty stays within the tolerance, placed at the worst sample point (a cut, else the
     * largest penalty)
     */
    public org.robustroute.robustness.index.Factor rerouteFactor() {
        SampleResult worst = null;
        for (SampleResult r : samples) {
            BlockVerdict v = r.verdict();
            if (worst == null || v.cut() && !worst.verdict().cut()
                    || v.cut() == worst.verdict().cut() && v.penalty() > worst.verdict().penalty()) {
                worst = r;
            }
        }
        double value = Math.max(0, Math.min(1, statistics.reroutability()));
        String reason = String.format(java.util.Locale.ROOT,
                "%.0f %% of the length re-routable within %.0f min (%s model, %d points, %d cut)", 100 * value,
                settings.toleranceS() / 60, settings.model().cliName(), statistics.points(), statistics.cutPoints());
        if (worst == null || !worst.verdict().affected()) {
            return org.robustroute.robustness.index.Factor.withoutPlace(REROUTE, value, reason);
        }
        int edge = worst.verdict().closedEdges().length > 0 ? worst.verdict().closedEdges()[0] : -1;
        String where = worst.verdict().cut() ? "; worst: a block here cuts the route"
                : String.format(java.util.Locale.ROOT, "; worst: a block here costs %.0f s", worst.verdict().penalty());
        return new org.robustroute.robustness.index.Factor(REROUTE, value, worst.point().lat(), worst.point().lon(),
                edge, reason + where);
    }
}
