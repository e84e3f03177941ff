package org.robustroute.app.gui.layer;

import java.awt.Color;

/** The colour scale of roadblock penalties: green (no delay) through yellow to red, magenta where cut. */
public final class PenaltyColours {
    /** Penalty shown yellow, seconds. */
    public static final double YELLOW_S = 120;
    /** Penalty shown fully red and above, seconds. */
    public static final double RED_S = 600;
    /** Colour of a block that cuts the route (no detour). */
    public static final Color CUT = new Color(0xE0, 0x00, 0xE0);

    private PenaltyColours() {
    }

    /** @return the colour of a penalty in seconds */
    public static Color of(double penaltyS) {
        if (penaltyS == Double.POSITIVE_INFINITY) {
            return CUT;
        }
        double p = Math.max(0, penaltyS);
        if (p <= YELLOW_S) {
            return mix(new Color(0x2E, 0xA0, 0x43), new Color(0xF2, 0xC9, 0x1F), p / YELLOW_S);
        }
        return mix(new Color(0xF2, 0xC9, 0x1F), new Color(0xD3, 0x2F, 0x2F),
                Math.min(1, (p - YELLOW_S) / (RED_S - YELLOW_S)));
    }

    private static Color mix(Color a, Color b, double t) {
        return new Color((int) Math.round(a.getRed() + t * (b.getRed() - a.getRed())),
                (int) Math.round(a.getGreen() + t * (b.getGreen() - a.getGreen())),
                (int) Math.round(a.getBlue() + t * (b.getBlue() - a.getBlue())));
    }
}
