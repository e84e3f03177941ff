package org.robustroute.app.gui;

import java.nio.file.Path;
import java.util.List;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.exposure.Threats;
import org.robustroute.robustness.sim.PenaltyModel;
import org.robustroute.robustness.sim.SimulationSettings;

/**
 * What a plan file holds: the graph it was made on, the end points, the conditions and the routes through their
 * checkpoints. Routes are stored by their checkpoints only; opening a plan routes through them again under the
 * plan's conditions, which gives the same paths on the same graph.
 *
 * @param graphFile   the graph file the plan was made on, absolute
 * @param graphSha256 SHA-256 of that file when the plan was saved, lower-case hex
 * @param start       start, or null
 * @param destination destination, or null
 * @param vehicle     the vehicle's name in config/vehicles, or null when the plan used plain fastest routing
 * @param weather     the weather in force, or null with plain fastest routing
 * @param threats     the threats in force (never null)
 * @param simulated   true when the routes had a current simulation: opening the plan runs it again
 * @param simulation  the simulation settings in force when the plan was saved; null in a version 1 plan, which
 *                    did not store them
 * @param routes      the listed routes in order
 */
record Plan(Path graphFile, String graphSha256, LatLon start, LatLon destination, String vehicle, Weather weather,
            Threats threats, boolean simulated, Simulation simulation, List<Route> routes) {

    /** The format version this program writes; it reads this one and every older one. */
    static final int VERSION = 2;
    /** The oldest format version this program reads (version 1 has no simulation settings). */
    static final int OLDEST_VERSION = 1;

    Plan {
        routes = List.copyOf(routes);
    }

    /** @return the same plan with other simulation settings */
    Plan withSimulation(Simulation s) {
        return new Plan(graphFile, graphSha256, start, destination, vehicle, weather, threats, simulated, s, routes);
    }

    /**
     * The simulation settings the operator chooses (the Simulation settings dialog); the rest of
     * {@link SimulationSettings} (threads, merging, histogram bins, search method) is the machine's and comes from
     * {@code config/simulation.yaml} of whoever opens the plan.
     *
     * @param spacingM     distance between equidistant blocks, metres (used when randomPoints is 0)
     * @param randomPoints random blocks per route, 0 for equidistant ones
     * @param seed         seed of the random blocks
     * @param radiusM      block radius, metres
     * @param toleranceS   detour time up to which a block counts as re-routable, seconds
     * @param model        the penalty model
     */
    record Simulation(double spacingM, int randomPoints, long seed, double radiusM, double toleranceS,
                      PenaltyModel model) {
        /** @return the chosen part of the settings */
        static Simulation of(SimulationSettings s) {
            return new Simulation(s.spacingM(), s.randomPoints(), s.seed(), s.radiusM(), s.toleranceS(), s.model());
        }

        /**
         * @return the settings with these values over the base's (the machine's part)
         * @throws IllegalArgumentException when a value is out of range
         */
        SimulationSettings over(SimulationSettings base) {
            return base.withSpacing(spacingM).withRandom(randomPoints, seed).withRadius(radiusM)
                    .withTolerance(toleranceS).withModel(model);
        }
    }

    /**
     * One listed route.
     *
     * @param label       its label in the list, for example "A"
     * @param colourRgb   its colour, 0xRRGGBB
     * @param checkpoints start, intermediate checkpoints and destination in order
     */
    record Route(String label, int colourRgb, List<LatLon> checkpoints) {
        Route {
            checkpoints = List.copyOf(checkpoints);
        }
    }
}
