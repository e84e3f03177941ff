package org.robustroute.app.gui;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.robustness.BearingAssessment;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.EdgeState;
import org.robustroute.robustness.index.Factor;
import org.robustroute.robustness.index.RobustnessIndex;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.RouteStatistics;

/**
 * What could stop the vehicle on a route, where and why, in plain words with units: one finding per factor of the
 * robustness index, at the factor's weakest place, from what the conditions weighting worked out there. Built off
 * the event thread (it asks the weighting), shown by the details box.
 */
final class RouteFindings {
    /**
     * One thing that could stop the vehicle.
     *
     * @param title    what it is about, for example "Soft ground"
     * @param text     the sentence, numbers with units
     * @param chance   the success probability of this factor over the route, 0 .. 1
     * @param lat      where, degrees (NaN when it has no place)
     * @param lon      where, degrees (NaN when it has no place)
     */
    record Finding(String title, String text, double chance, double lat, double lon) {
        boolean hasPlace() {
            return !Double.isNaN(lat) && !Double.isNaN(lon);
        }
    }

    /** A factor at least this likely to pass says so instead of naming an arbitrary "weakest" place. */
    static final double CERTAIN = 0.9995;

    private RouteFindings() {
    }

    /** @return the findings of the index's factors, explained by the weighting at each weakest place */
    static List<Finding> of(RobustnessIndex index, ConditionsWeighting w) {
        List<Finding> out = new ArrayList<>();
        for (Factor f : index.factors()) {
            EdgeState st = f.edge() >= 0 && w != null ? w.explain(f.edge()) : null;
            boolean place = f.value() < CERTAIN || st != null && !st.open();
            out.add(new Finding(title(f.name()), sentence(f, st), f.value(), place ? f.lat() : Double.NaN,
                    place ? f.lon() : Double.NaN));
        }
        return out;
    }

    /** @return the finding of the roadblock simulation's re-route factor */
    static Finding reroute(RouteSimulation sim) {
        Factor f = sim.rerouteFactor();
        RouteStatistics st = sim.statistics();
        String worst = st.cutPoints() > 0 ? "where a block cuts the route no detour reaches the destination"
                : st.maxFinite() > 0 ? String.format(Locale.ROOT, "the worst block costs a detour of +%.1f min",
                st.maxFinite() / 60) : "no block delays the route";
        return new Finding("Roadblocks", String.format(Locale.ROOT, "%.0f %% of the length can be driven around "
                        + "within %.0f min when blocked (%d points tried, %d cut the route); %s.", 100 * f.value(),
                sim.settings().toleranceS() / 60, st.points(), st.cutPoints(), worst), f.value(), f.lat(), f.lon());
    }

    static String title(String factor) {
        return switch (factor) {
            case ConditionsWeighting.SLOPE -> "Steep ground";
            case ConditionsWeighting.BEARING -> "Soft ground";
            case ConditionsWeighting.EXPOSURE -> "Threats";
            case RouteSimulation.REROUTE -> "Roadblocks";
            default -> factor;
        };
    }

    private static String sentence(Factor f, EdgeState st) {
        if (f.value() >= CERTAIN && (st == null || st.open())) {
            return switch (f.name()) {
                case ConditionsWeighting.SLOPE -> "no slope on this route is too steep for the vehicle.";
                case ConditionsWeighting.BEARING -> "the ground carries the vehicle all along the route.";
                case ConditionsWeighting.EXPOSURE -> "no threat sees the route.";
                default -> "nothing on this route.";
            };
        }
        if (st == null) {
            return f.value() >= 1 ? "nothing on this route." : String.format(Locale.ROOT, "%.0f %% chance to pass.",
                    100 * f.value());
        }
        String s = switch (f.name()) {
            case ConditionsWeighting.SLOPE -> String.format(Locale.ROOT, "the steepest place climbs %.1f° on "
                            + "%s (friction %.2f), the vehicle manages %.1f°; it leans %.1f° sideways, it tips at "
                            + "%.1f°.",
                    Math.abs(st.gradeDeg()), words(st.surface().configName()), st.mu(), st.climbMaxDeg(),
                    Math.abs(st.crossSlopeDeg()), st.tippingDeg());
            case ConditionsWeighting.BEARING -> bearing(st);
            default -> st.worstThreat() == null ? "no threat sees the route."
                    : String.format(Locale.ROOT, "in view of %s (%s, range %,.0f m).", st.worstThreat().name(),
                    ThreatDialog.words(st.worstThreat().kind()), st.worstThreat().rangeM());
        };
        if (!st.open()) {
            s = "closed here: " + st.closedReason() + "; " + s;
        }
        return s;
    }

    private static String bearing(EdgeState st) {
        if (!Double.isNaN(st.iceNeededCm())) {
            return String.format(Locale.ROOT, "the ice is %.1f cm thick where %.1f cm are needed to carry the vehicle.",
                    st.iceCm(), st.iceNeededCm());
        }
        BearingAssessment b = st.bearing();
        if (b == null) {
            return "the route stays on paved ground.";
        }
        return String.format(Locale.ROOT, "%s at %.0f %% moisture%s carries %,.0f kPa, the wheels press %,.0f kPa.",
                words(b.soil()), b.moisturePct(), b.frozen() ? " (frozen)" : "", b.qfKpa(), b.pressureKpa());
    }

    private static String words(String configName) {
        return configName.replace('_', ' ').replace('-', ' ');
    }
}
