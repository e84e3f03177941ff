package org.robustroute.app.report;

import java.awt.Color;
import java.util.Locale;

/**
 * The one colour scale of roadblock penalties, shared by the map of the desktop application and the exported
 * files (GeoJSON {@code stroke}, the report's {@code colour_hex}) so that both show a block in the same colour.
 * A penalty is normalised as in the study's eq. 2.11, divided by the worst finite penalty over the routes shown,
 * and that value runs from green (no delay) through yellow (half the worst) to red (the worst); magenta where the
 * block cuts the route.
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
     * @param penaltyS     the penalty, seconds; +Infinity when cut
     * @param worstFiniteS the worst finite penalty over the routes shown, seconds (0 when none costs anything)
     * @return the colour of the penalty
     */
    public static Color of(double penaltyS, double worstFiniteS) {
        if (penaltyS == Double.POSITIVE_INFINITY) {
            return CUT;
        }
        return ofValue(worstFiniteS > 0 ? penaltyS / worstFiniteS : 0);
    }

    /**
     * @param value the normalised penalty in [0, 1] (clamped), NaN for a cut, as
     *              {@link org.robustroute.robustness.sim.SimulationRun#colourValue} gives it
     * @return the colour of the value
     */
    public static Color ofValue(double value) {
        if (Double.isNaN(value)) {
            return CUT;
        }
        double v = Math.max(0, Math.min(1, value));
        return v <= 0.5 ? mix(GREEN, YELLOW, 2 * v) : mix(YELLOW, RED, 2 * v - 1);
    }

    /** @return {@code #rrggbb} of {@link #ofValue(double)} */
    public static String hex(double value) {
        return hex(ofValue(value));
    }

    /** @return the colour as {@code #rrggbb} */
    public static String hex(Color c) {
        return String.format(Locale.ROOT, "#%02x%02x%02x", c.getRed(), c.getGreen(), c.getBlue());
    }

    private static Color mix(Color a, Color b, double t) {
        return new Color((int) Math.round(a.getRed() + t * (b.getRed() - a.getRed())),
                (int) Math.round(a.getGreen() + t * (b.getGreen() - a.getGreen())),
                (int) Math.round(a.getBlue() + t * (b.getBlue() - a.getBlue())));
    }
}
