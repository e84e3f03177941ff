package org.robustroute.app.gui.layer;

import java.awt.Color;
import java.util.List;
import org.robustroute.app.gui.PlannedRoute;
import org.robustroute.app.gui.SimulationView;

/**
 * The colour scale of roadblock penalties, normalised as in the study's eq. 2.11: a penalty is divided by the
 * worst finite penalty over all routes shown, and that value runs from green (no delay) through yellow (half the
 * worst) to red (the worst); magenta where the block cuts the route.
 */
public final class PenaltyColours {
    /** Colour of a block that cuts the route (no detour). */
    public static final Color CUT = new Color(0xE0, 0x00, 0xE0);
    private static final Color GREEN = new Color(0x2E, 0xA0, 0x43);
    private static final Color YELLOW = new Color(0xF2, 0xC9, 0x1F);
    private static final Color RED = new Color(0xD3, 0x2F, 0x2F);

    private PenaltyColours() {
    }

    /**
     * @param penaltyS      the penalty, seconds; +Infinity when cut
     * @param worstFiniteS  the worst finite penalty over the routes shown, seconds
     * @return the colour of the penalty
     */
    public static Color of(double penaltyS, double worstFiniteS) {
        if (penaltyS == Double.POSITIVE_INFINITY) {
            return CUT;
        }
        double v = worstFiniteS > 0 ? Math.max(0, Math.min(1, penaltyS / worstFiniteS)) : 0;
        return v <= 0.5 ? mix(GREEN, YELLOW, 2 * v) : mix(YELLOW, RED, 2 * v - 1);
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

    private static Color mix(Color a, Color b, double t) {
        return new Color((int) Math.round(a.getRed() + t * (b.getRed() - a.getRed())),
                (int) Math.round(a.getGreen() + t * (b.getGreen() - a.getGreen())),
                (int) Math.round(a.getBlue() + t * (b.getBlue() - a.getBlue())));
    }
}
