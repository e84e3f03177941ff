package org.robustroute.app.gui;

import java.awt.Color;

/** Colours and labels of listed routes: distinct hues that stand out on the road map. */
public final class RouteColours {
    private static final Color[] PALETTE = {
        new Color(0x1E88E5), new Color(0x8E24AA), new Color(0x00897B), new Color(0xF4511E),
        new Color(0x3949AB), new Color(0x6D4C41), new Color(0xC0CA33), new Color(0xD81B60),
    };

    private RouteColours() {
    }

    /** @return the colour of the i-th route */
    public static Color colour(int i) {
        return PALETTE[Math.floorMod(i, PALETTE.length)];
    }

    /** @return the label of the i-th route: A, B, ..., Z, A2, B2, ... */
    public static String label(int i) {
        String base = String.valueOf((char) ('A' + i % 26));
        return i < 26 ? base : base + (i / 26 + 1);
    }
}
