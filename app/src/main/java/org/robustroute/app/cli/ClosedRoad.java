package org.robustroute.app.cli;

import org.robustroute.graph.ShortestWeighting;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.rules.RuleVerdicts;
import org.robustroute.graph.rules.RulesWeighting;
import org.robustroute.robustness.ConditionsWeighting;

/**
 * Why a road is closed to the route, in the words of a refusal of a start, via point or destination whose nearest
 * roads are all closed: the vehicle's road rules, a no-go threat zone, or the vehicle model under the weather
 * (soil that does not carry it, a grade it cannot climb, ice too thin ...).
 */
final class ClosedRoad {
    private ClosedRoad() {
    }

    /**
     * @param w    the weighting the point is placed with (road rules around the time weighting)
     * @param edge an edge the weighting closes
     * @return for example "closed for this vehicle in this weather (soil does not carry the vehicle ...)"
     */
    static String describe(Weighting w, int edge) {
        if (w instanceof RulesWeighting rules) {
            return rules.allowed(edge) ? describe(rules.base(), edge)
                    : "closed to this vehicle by its road rules (" + rules.explain(edge) + ")";
        }
        if (w instanceof ShortestWeighting shortest) {
            return describe(shortest.timeWeighting(), edge);
        }
        if (w instanceof ConditionsWeighting conditions) {
            String why = conditions.explain(edge).closedReason();
            RuleVerdicts rules = conditions.roadRules();
            if (ConditionsWeighting.NO_GO.equals(why)) {
                return "closed by a no-go threat zone";
            }
            // the weighting names the ground, slope or ice first, and a road rule only on ground the vehicle can use
            if (why != null && rules != null && rules.verdict(edge) != RuleVerdicts.OPEN
                    && why.startsWith(rules.explain(edge))) {
                return "closed to this vehicle by its road rules (" + why + ")";
            }
            if (why != null) {
                return "closed for this vehicle in this weather (" + why + ")";
            }
        }
        // the plain travel-time weighting closes only road and land classes the default vehicle cannot use
        return "closed for this vehicle";
    }
}
