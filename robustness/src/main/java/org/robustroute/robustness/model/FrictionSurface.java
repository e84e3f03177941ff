package org.robustroute.robustness.model;

import java.util.Locale;
import org.robustroute.graph.Surface;

/**
 * Friction categories of the ground (MODELS.md section 4): the four stored surfaces plus snow and ice, which only
 * the weather makes.
 */
public enum FrictionSurface {
    ASPHALT, CONCRETE, GRAVEL, OFFROAD, SNOW, ICE;

    /** @return the category of a surface stored in the graph */
    public static FrictionSurface of(Surface s) {
        return switch (s) {
            case ASPHALT -> ASPHALT;
            case CONCRETE -> CONCRETE;
            case GRAVEL -> GRAVEL;
            case OFFROAD -> OFFROAD;
            // a grade3 track grips like gravel; its soil part is checked for bearing (ConditionsWeighting)
            case MIXED -> GRAVEL;
        };
    }

    /** @return true for surfaces paved with asphalt or concrete */
    public boolean isPaved() {
        return this == ASPHALT || this == CONCRETE;
    }

    /** @return the lower-case name used in config files */
    public String configName() {
        return name().toLowerCase(Locale.ROOT);
    }
}
