package org.robustroute.app.gui;

import java.util.List;

/**
 * The result of the roadblock simulation of one route as the GUI shows it: one sample per blocked point along
 * the route.
 *
 * @param samples samples in travel order
 */
public record SimulationView(List<Sample> samples) {

    /**
     * One simulated roadblock.
     *
     * @param lat        latitude of the blocked point, degrees
     * @param lon        longitude of the blocked point, degrees
     * @param penaltyS   extra travel time of the best detour, seconds; +Infinity when the block cuts the route
     * @param detourLats latitudes of the detour polyline, degrees (empty when cut)
     * @param detourLons longitudes of the detour polyline, degrees (empty when cut)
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

    /** @return the finite penalties, seconds */
    public double[] finitePenalties() {
        return samples.stream().filter(s -> !s.isCut()).mapToDouble(Sample::penaltyS).toArray();
    }

    /** @return the number of samples where the route is cut */
    public long cutCount() {
        return samples.stream().filter(Sample::isCut).count();
    }
}
