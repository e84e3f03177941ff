package org.robustroute.robustness.index;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.EdgeGeometry;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.EdgeState;

/**
 * The physical factors of a route's robustness index (MODELS.md section 2), invariant to how the route is cut into
 * edges.
 * <p>
 * Slope and bearing: the route is grouped into ground units, maximal runs of consecutive segments on the same
 * ground ({@link ConditionsWeighting#groundUnit}). A unit shares one uncertainty (one moisture error over a field,
 * one DEM error over a slope), so it counts with its weakest P, P_min, as {@code 1 + l / L_c} independent trials:
 * {@code -ln P_unit = (1 + l / L_c)(-ln P_min)}, l its length and L_c the factor's correlation length. The factor is
 * {@code exp(sum ln P_unit)}. Splitting an edge leaves the units, their lengths and their P_min unchanged; a longer
 * stretch of the same ground is never safer; a single short bad spot counts fully (a 20 m bog of P_min 0.5 gives at
 * most 0.5). A segment covering part of an edge counts with the edge's verdict and its share of the length.
 * <p>
 * Exposure is a hazard accumulated over time, discretisation-free already: a part of an edge counts as
 * {@code P^share}, and the factor is the product.
 * <p>
 * Each factor names its weakest unit (for exposure, its weakest segment): where it is (the middle of its weakest
 * edge), its P and why.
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

    /** @return {@code -ln P_unit = (1 + l / L_c)(-ln P_min)}; +Infinity for P_min 0, exactly 0 for P_min 1 */
    public static double unitRisk(double pMin, double lengthM, double correlationM) {
        if (pMin >= 1) {
            return 0;
        }
        return (1 + lengthM / correlationM) * -Math.log(pMin);
    }

    /**
     * @return true when a unit (risk r, weakest P p, length l) is weaker than the weakest so far: larger risk; on a
     * tie (for example every unit certain) the lower P, then the longer unit, so that a certain route names its
     * longest stretch rather than a sliver at the start
     */
    private static boolean weaker(double r, double p, double l, double worstRisk, double worstP, double worstLength) {
        if (r != worstRisk) {
            return r > worstRisk;
        }
        if (p != worstP) {
            return p < worstP;
        }
        return l > worstLength;
    }

    private static Factor factor(String name, EdgePath path, ConditionsWeighting w) {
        boolean grouped = !name.equals(ConditionsWeighting.EXPOSURE);
        double lc = w.correlationLengthM(name);
        Graph g = path.graph();
        double risk = 0;
        // the unit being built
        int unitKey = Integer.MIN_VALUE;
        double unitLength = 0;
        double unitMin = 2;
        EdgePath.Segment unitWorst = null;
        double unitStartM = 0;
        double along = 0;
        // the weakest unit so far
        double worstRisk = -1;
        double worstP = 2;
        double worstLength = 0;
        double worstStartM = 0;
        EdgePath.Segment worst = null;
        for (EdgePath.Segment s : path.segments()) {
            double share = s.share();
            if (share <= 0) {
                continue;
            }
            double len = share * g.length(s.edge());
            double p = w.factorProbability(name, s.edge());
            if (!grouped) {
                p = Math.pow(p, share);
                double r = p >= 1 ? 0 : -Math.log(p);
                risk += r;
                if (weaker(r, p, len, worstRisk, worstP, worstLength)) {
                    worstRisk = r;
                    worstP = p;
                    worst = s;
                    worstLength = len;
                    worstStartM = along;
                }
                along += len;
                continue;
            }
            int key = w.groundUnit(s.edge());
            if (key != unitKey && unitWorst != null) {
                double r = unitRisk(unitMin, unitLength, lc);
                risk += r;
                if (weaker(r, unitMin, unitLength, worstRisk, worstP, worstLength)) {
                    worstRisk = r;
                    worstP = unitMin;
                    worst = unitWorst;
                    worstLength = unitLength;
                    worstStartM = unitStartM;
                }
                unitWorst = null;
            }
            if (unitWorst == null) {
                unitKey = key;
                unitLength = 0;
                unitMin = 2;
                unitStartM = along;
            }
            unitLength += len;
            if (p < unitMin) {
                unitMin = p;
                unitWorst = s;
            }
            along += len;
        }
        if (grouped && unitWorst != null) {
            double r = unitRisk(unitMin, unitLength, lc);
            risk += r;
            if (weaker(r, unitMin, unitLength, worstRisk, worstP, worstLength)) {
                worstP = unitMin;
                worst = unitWorst;
                worstLength = unitLength;
                worstStartM = unitStartM;
            }
        }
        if (worst == null) {
            return Factor.withoutPlace(name, 1, "empty route");
        }
        double value = Math.max(0, Math.min(1, Math.exp(-risk)));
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
        String where = grouped
                ? String.format(Locale.ROOT, "weakest unit %.0f m from %.0f m along, P_min %.4f (unit P %.4f), ",
                worstLength, worstStartM, worstP, Math.exp(-unitRisk(worstP, worstLength, lc)))
                : String.format(Locale.ROOT, "weakest P %.4f, ", worstP);
        return new Factor(name, value, at[0], at[1], worst.edge(), where + reason);
    }
}
