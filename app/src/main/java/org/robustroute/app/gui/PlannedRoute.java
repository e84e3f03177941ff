package org.robustroute.app.gui;

import java.awt.Color;
import java.util.List;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.routing.EdgePath;

/**
 * One route shown in the route list: its label and colour, the checkpoints it was computed through (start,
 * intermediate checkpoints, destination) and the path. Immutable; an edit makes a new instance.
 *
 * @param label       short name shown in the list, for example "A"
 * @param colour      colour on the map and in the list
 * @param checkpoints the points the route passes in order, start and destination included
 * @param path        the computed path
 * @param robustness  robustness index and its factors, or null when not computed
 * @param simulation  roadblock simulation of the path, or null when not simulated
 * @param stale       true when the simulation belongs to older conditions and must be run again
 */
public record PlannedRoute(String label, Color colour, List<LatLon> checkpoints, EdgePath path,
                           RobustnessView robustness, SimulationView simulation, boolean stale) {

    public PlannedRoute {
        checkpoints = List.copyOf(checkpoints);
    }

    /** @return the route with another path through new checkpoints, simulation dropped */
    public PlannedRoute withPath(List<LatLon> newCheckpoints, EdgePath newPath, RobustnessView newRobustness) {
        return new PlannedRoute(label, colour, newCheckpoints, newPath, newRobustness, null, false);
    }

    /** @return the route re-planned under new conditions; an old simulation is kept but marked stale */
    public PlannedRoute replanned(EdgePath newPath, RobustnessView newRobustness) {
        return new PlannedRoute(label, colour, checkpoints, newPath, newRobustness, simulation, simulation != null);
    }

    /** @return the route with a simulation result */
    public PlannedRoute withSimulation(SimulationView s) {
        return new PlannedRoute(label, colour, checkpoints, path, robustness, s, false);
    }

    /** @return the route with another robustness index (for example with the re-routability factor added) */
    public PlannedRoute withRobustness(RobustnessView r) {
        return new PlannedRoute(label, colour, checkpoints, path, r, simulation, stale);
    }

    /** @return the route under another label */
    public PlannedRoute withLabel(String newLabel) {
        return new PlannedRoute(newLabel, colour, checkpoints, path, robustness, simulation, stale);
    }

    /** @return the route with its simulation marked as belonging to older conditions */
    public PlannedRoute markedStale() {
        return new PlannedRoute(label, colour, checkpoints, path, robustness, simulation, simulation != null);
    }

    /** @return travel time, seconds */
    public double timeS() {
        return path.timeS();
    }

    /** @return length, metres */
    public double lengthM() {
        return path.lengthM();
    }
}
