package org.robustroute.app.cli;

import org.robustroute.graph.routing.EdgePath;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.index.RouteRobustness;

/**
 * The robustness index printed with each route of {@code route} when it runs with the conditions weighting
 * ({@link ConditionsOptions}).
 */
final class RouteConditions {
    private RouteConditions() {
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
        figures.put("success_probability", idx.successProbability());
        figures.put("robustness_index", idx.value());
        for (org.robustroute.robustness.index.Factor f : idx.factors()) {
            figures.put("robustness_" + f.name(), f.value());
        }
    }
}
