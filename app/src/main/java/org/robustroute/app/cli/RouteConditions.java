package org.robustroute.app.cli;

import java.nio.file.Path;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.index.RouteRobustness;

/**
 * The {@code --vehicle}, {@code --weather} and {@code --threats} options of {@code route}: a conditions-aware
 * weighting and the robustness index printed with each route.
 */
final class RouteConditions {
    private RouteConditions() {
    }

    /** @return true when any of the options was given */
    static boolean requested(String vehicle, String weather, Path threats) {
        return vehicle != null || weather != null || threats != null;
    }

    /**
     * @param vehicle a name of config/vehicles/ or a YAML file, null for the default truck
     * @param weather a preset or a YAML file, null for dry-summer
     * @param threats a GeoJSON file or null
     */
    static ConditionsWeighting weighting(Graph g, ConfigSource cs, RoadSpeeds speeds, String vehicle, String weather,
                                         Path threats) {
        return new ConditionsWeighting(g, speeds, Conditions.load(cs, vehicle, weather, threats));
    }

    /**
     * @param cw the conditions weighting the route was found with, or null
     * @return the robustness index of the route with its factors, or an empty string without conditions
     */
    static String describe(ConditionsWeighting cw, EdgePath p) {
        if (cw == null) {
            return "";
        }
        return RouteRobustness.evaluate(p, cw).describe() + System.lineSeparator();
    }

    /** Adds the robustness index and each factor to the export figures of a route (nothing without conditions). */
    static void addFigures(ConditionsWeighting cw, EdgePath p,
                           java.util.Map<String, Object> figures) {
        if (cw == null) {
            return;
        }
        org.robustroute.robustness.index.RobustnessIndex idx = RouteRobustness.evaluate(p, cw);
        figures.put("robustness_index", idx.value());
        for (org.robustroute.robustness.index.Factor f : idx.factors()) {
            figures.put("robustness_" + f.name(), f.value());
        }
    }
}
