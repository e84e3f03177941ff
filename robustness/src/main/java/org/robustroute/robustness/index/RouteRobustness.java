package org.robustroute.robustness.index;

import java.util.ArrayList;
import java.util.List;
import org.robustroute.graph.EdgeGeometry;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.EdgeState;

/**
 * The physical factors of a route's robustness index (MODELS.md section 2): for slope, bearing and exposure, the
 * path's success probability {@code exp(sum ln P_i)} over its segments and the weakest segment (smallest P_i),
 * located at the middle of that segment.
 * <p>
 * Slope and bearing are verdicts about the ground of an edge, so a segment covering part of an edge counts with
 * the edge's whole P. Exposure is a hazard accumulated over time, so a part of an edge counts as
 * {@code P^share}.
 */
public final class RouteRobustness {
    private RouteRobustness() {
    }

    /** @return the index of the path under the weighting's conditions, combined by the configured rule */
    public static RobustnessIndex evaluate(EdgePath path, ConditionsWeighting w) {
        return RobustnessIndex.combine(factors(path, w), w.conditions().settings().combination());
    }

    /** @return the slope, bearing and exposure factors of the path */
    public static List<Factor> factors(EdgePath path, ConditionsWeighting w) {
        List<Factor> out = new ArrayList<>();
        for (String name : List.of(ConditionsWeighting.SLOPE, ConditionsWeighting.BEARING,
                ConditionsWeighting.EXPOSURE)) {
            out.add(factor(name, path, w));
        }
        return out;
    }

    private static Factor factor(String name, EdgePath path, ConditionsWeighting w) {
        boolean perShare = name.equals(ConditionsWeighting.EXPOSURE);
        double logSum = 0;
        double worstP = 2;
        EdgePath.Segment worst = null;
        for (EdgePath.Segment s : path.segments()) {
            double share = s.share();
            if (share <= 0) {
                continue;
            }
            double p = w.factorProbability(name, s.edge());
            if (perShare) {
                p = Math.pow(p, share);
            }
            logSum += Math.log(p);
            if (p < worstP) {
                worstP = p;
                worst = s;
            }
        }
        double value = Math.max(0, Math.min(1, Math.exp(logSum)));
        if (worst == null) {
            return Factor.withoutPlace(name, 1, "empty route");
        }
        Graph g = path.graph();
        double[] at = EdgeGeometry.pointAt(g, worst.edge(), (worst.from() + worst.to()) / 2);
        EdgeState st = w.explain(worst.edge());
        String reason = switch (name) {
            case ConditionsWeighting.SLOPE -> st.slopeReason();
            case ConditionsWeighting.BEARING -> st.bearingReason();
            default -> st.exposureReason();
        };
        if (!st.open()) {
            reason = st.closedReason().contains(reason) ? "closed: " + st.closedReason()
                    : "closed: " + st.closedReason() + "; " + reason;
        }
        return new Factor(name, value, at[0], at[1], worst.edge(),
                String.format(java.util.Locale.ROOT, "weakest P %.4f, %s", worstP, reason));
    }
}
