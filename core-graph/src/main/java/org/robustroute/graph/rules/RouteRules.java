package org.robustroute.graph.rules;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.EdgePath;

/**
 * The road rules a route passes, for people: every limit that binds the vehicle with its margin ("bridge KU 18:
 * maxweight 30 t, vehicle 15 t"), every limit that could not be read, and the destination-only stretches it uses
 * at its ends.
 */
public final class RouteRules {
    private RouteRules() {
    }

    /** @return one line per limit or warning along the route, in travel order, each once */
    public static List<String> describe(RuleVerdicts verdicts, EdgePath path) {
        Graph g = path.graph();
        Set<String> lines = new LinkedHashSet<>();
        for (EdgePath.Segment s : path.segments()) {
            int e = s.edge();
            if (g.ruleId(e) == 0) {
                continue;
            }
            String where = where(g, e);
            for (String limit : verdicts.limits(e)) {
                lines.add((limit.contains("could not be read") ? "warning: " : "") + where + ": " + limit);
            }
            if (verdicts.verdict(e) == RuleVerdicts.DESTINATION) {
                lines.add(where + ": destination only");
            }
        }
        return new ArrayList<>(lines);
    }

    /** @return "bridge KU 18", "Bayreuther Straße" or "way 14178505" */
    static String where(Graph g, int e) {
        String name = g.name(e);
        String what = name != null ? name : "way " + g.osmWayId(e);
        return g.hasFlag(e, EdgeFlags.BRIDGE) ? "bridge " + what : what;
    }
}
