package org.robustroute.app.report;

import org.robustroute.robustness.index.RobustnessIndex;
import org.robustroute.robustness.sim.RouteSimulation;

/**
 * A simulated route with what the reports show next to it.
 *
 * @param label      the route's name, for example "best" or "alternative 1"
 * @param simulation its roadblock simulation
 * @param index      its robustness index with the reroute factor, or null when none was computed
 */
public record SimulatedRoute(String label, RouteSimulation simulation, RobustnessIndex index) {
}
