package org.robustroute.app.gui;

import java.nio.file.Path;
import java.util.List;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.exposure.Threats;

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
 * @param routes      the listed routes in order
 */
record Plan(Path graphFile, String graphSha256, LatLon start, LatLon destination, String vehicle, Weather weather,
            Threats threats, boolean simulated, List<Route> routes) {

    /** The format version this program writes and reads. */
    static final int VERSION = 1;

    Plan {
        routes = List.copyOf(routes);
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
