package org.robustroute.app.gui;

import java.util.ArrayList;
import java.util.List;
import org.robustroute.robustness.sim.BlockVerdict;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.SampleResult;

/**
 * The roadblock simulation of one route as the GUI shows it: one sample per blocked point along the route, with
 * the simulator's own result kept for statistics, reports and exports.
 *
 * @param samples samples in travel order
 * @param source  the simulator's result, or null for a view built by hand (tests)
 */
public record SimulationView(List<Sample> samples, RouteSimulation source) {

    /**
     * One simulated roadblock.
     *
     * @param lat        latitude of the blocked point, degrees
     * @param lon        longitude of the blocked point, degrees
     * @param penaltyS   extra travel time of the best detour, seconds; +Infinity when the block cuts the route
     * @param detourLats latitudes of the detour polyline, degrees (empty when cut or unaffected)
     * @param detourLons longitudes of the detour polyline, degrees (empty when cut or unaffected)
     */
    public record Sample(double lat, double lon, double penaltyS, double[] detourLats, double[] detourLons) {
        /** @return true when no detour exists */
        public boolean isCut() {
            return penaltyS == Double.POSITIVE_INFINITY;
        }
    }

    public SimulationView {
        samples = List.copyOf(samples);
    }

    /** @return the view of a simulator result */
    public static SimulationView of(RouteSimulation sim) {
        List<Sample> out = new ArrayList<>(sim.samples().size());
        for (SampleResult r : sim.samples()) {
            BlockVerdict v = r.verdict();
            double[][] d = v.detour() == null ? new double[][]{{}, {}} : v.detour().polyline();
            out.add(new Sample(r.point().lat(), r.point().lon(), v.cut() ? Double.POSITIVE_INFINITY : v.penalty(),
                    d[0], d[1]));
        }
        return new SimulationView(out, sim);
    }

    /** @return the finite penalties, seconds */
    public double[] finitePenalties() {
        return samples.stream().filter(s -> !s.isCut()).mapToDouble(Sample::penaltyS).toArray();
    }

    /** @return the number of samples where the route is cut */
    public long cutCount() {
        return samples.stream().filter(Sample::isCut).count();
    }
}
