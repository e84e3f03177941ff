package org.robustroute.robustness.sim;

import java.util.Locale;

/** How the extra cost of a roadblock is counted (DESIGN.md, section Simulation). */
public enum PenaltyModel {
    /** The block is known before departure: penalty = d'(s,t) - d(s,t). */
    KNOWN,
    /**
     * The vehicle follows the route to the last node u before the block, then re-plans from there, driving back if
     * it must: penalty = d_route(s,u) + d'(u,t) - d(s,t). Never cheaper than {@link #KNOWN}.
     */
    DISCOVERED;

    /** @return the lower-case name used in config and on the command line */
    public String cliName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** @throws IllegalArgumentException naming the valid values */
    public static PenaltyModel parse(String text) {
        for (PenaltyModel m : values()) {
            if (m.cliName().equalsIgnoreCase(text == null ? "" : text.trim())) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown penalty model '" + text + "'; use discovered or known");
    }
}
