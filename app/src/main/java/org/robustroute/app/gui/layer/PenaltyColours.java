package org.robustroute.app.gui.layer;

import java.awt.Color;
import java.util.List;
import org.robustroute.app.gui.PlannedRoute;
import org.robustroute.app.gui.SimulationView;

/**
 * The penalty colours of the map layers: the scale of {@link org.robustroute.app.report.PenaltyColours}, which the
 * exported files use too, over the worst finite penalty of the routes shown.
 */
public final class PenaltyColours {
    /** Colour of a block that cuts the route (no detour). */
    public static final Color CUT = org.robustroute.app.report.PenaltyColours.CUT;

    private PenaltyColours() {
    }

    /**
     * @param penaltyS      the penalty, seconds; +Infinity when cut
     * @param worstFiniteS  the worst finite penalty over the routes shown, seconds
     * @return the colour of the penalty
     */
    public static Color of(double penaltyS, double worstFiniteS) {
        return org.robustroute.app.report.PenaltyColours.of(penaltyS, worstFiniteS);
    }

    /** @return the worst finite penalty over the routes' simulations, seconds (0 when there is none) */
    public static double worstFinite(List<PlannedRoute> routes) {
        double worst = 0;
        for (PlannedRoute r : routes) {
            SimulationView sim = r.simulation();
            if (sim != null) {
                for (double p : sim.finitePenalties()) {
                    worst = Math.max(worst, p);
                }
            }
        }
        return worst;
    }
}
