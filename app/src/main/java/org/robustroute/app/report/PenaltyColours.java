package org.robustroute.app.report;

import java.util.Locale;

/**
 * The colour ramp of penalty maps: green (no penalty) through yellow to red (the worst finite penalty of the run),
 * magenta for a cut, as in the study's figures.
 */
public final class PenaltyColours {
    /** Colour of a cut (no way round). */
    public static final String CUT = "#ff00ff";

    private PenaltyColours() {
    }

    /** @return {@code #rrggbb} for a colour value in [0, 1]; NaN (cut) gives magenta */
    public static String hex(double value) {
        if (Double.isNaN(value)) {
            return CUT;
        }
        double v = Math.max(0, Math.min(1, value));
        int r = (int) Math.round(255 * Math.min(1, 2 * v));
        int g = (int) Math.round(255 * Math.min(1, 2 * (1 - v)));
        return String.format(Locale.ROOT, "#%02x%02x00", r, g);
    }
}
